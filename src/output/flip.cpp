#include "output/flip.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/check.h"

namespace tl {
namespace {

using Plane = std::vector<float>;
using Kernel = std::vector<double>;  // taps −r … r

constexpr double kPi = std::numbers::pi;
constexpr double kQc = 0.7, kPc = 0.4, kPt = 0.95, kQf = 0.5, kFeatureWidth = 0.082;
constexpr std::array<double, 3> kWhite{0.950428545, 1.0, 1.088900371};  // D65, Y = 1

std::array<double, 3> rgb_to_xyz(const std::array<double, 3>& c) {
  return {0.4124564 * c[0] + 0.3575761 * c[1] + 0.1804375 * c[2],
          0.2126729 * c[0] + 0.7151522 * c[1] + 0.0721750 * c[2],
          0.0193339 * c[0] + 0.1191920 * c[1] + 0.9503041 * c[2]};
}

std::array<double, 3> xyz_to_rgb(const std::array<double, 3>& c) {
  return {3.2404542 * c[0] - 1.5371385 * c[1] - 0.4985314 * c[2],
          -0.9692660 * c[0] + 1.8760108 * c[1] + 0.0415560 * c[2],
          0.0556434 * c[0] - 0.2040259 * c[1] + 1.0572252 * c[2]};
}

// Linearised CIELAB: Y = 116·y − 16, Cx = 500·(x − y), Cz = 200·(y − z), x = X/Xn, …
std::array<double, 3> xyz_to_ycxcz(const std::array<double, 3>& c) {
  const double x = c[0] / kWhite[0], y = c[1] / kWhite[1], z = c[2] / kWhite[2];
  return {116 * y - 16, 500 * (x - y), 200 * (y - z)};
}

std::array<double, 3> ycxcz_to_xyz(const std::array<double, 3>& c) {
  const double y = (c[0] + 16) / 116;
  return {(c[1] / 500 + y) * kWhite[0], y * kWhite[1], (y - c[2] / 200) * kWhite[2]};
}

// CIELAB of linear RGB, then Hunt's adjustment: a and b scaled by L/100.
std::array<double, 3> hunt_lab(const std::array<double, 3>& rgb) {
  const std::array<double, 3> xyz = rgb_to_xyz(rgb);
  const auto f = [](double t) {
    const double d = 6.0 / 29;
    return t > d * d * d ? std::cbrt(t) : t / (3 * d * d) + 4.0 / 29;
  };
  const double fx = f(xyz[0] / kWhite[0]), fy = f(xyz[1] / kWhite[1]), fz = f(xyz[2] / kWhite[2]);
  const double l = 116 * fy - 16;
  return {l, 0.01 * l * 500 * (fx - fy), 0.01 * l * 200 * (fy - fz)};
}

double hyab(const std::array<double, 3>& p, const std::array<double, 3>& q) {
  return std::abs(p[0] - q[0]) + std::hypot(p[1] - q[1], p[2] - q[2]);
}

// The three opponent planes of an image, its colour clamped to [0, 1] first.
std::array<Plane, 3> opponent_planes(const LinearRgbImage& im) {
  const std::size_t n = static_cast<std::size_t>(im.width) * static_cast<std::size_t>(im.height);
  std::array<Plane, 3> out{Plane(n), Plane(n), Plane(n)};
  for (std::size_t i = 0; i < n; ++i) {
    std::array<double, 3> c{};
    for (int k = 0; k < 3; ++k) c[k] = std::clamp(double(im.rgb[3 * i + k]), 0.0, 1.0);
    const std::array<double, 3> o = xyz_to_ycxcz(rgb_to_xyz(c));
    for (int k = 0; k < 3; ++k) out[k][i] = static_cast<float>(o[k]);
  }
  return out;
}

// `plane` convolved with kx along rows and ky along columns, the border pixel repeated.
Plane convolve(const Plane& plane, int w, int h, const Kernel& kx, const Kernel& ky) {
  const int rx = static_cast<int>(kx.size() / 2), ry = static_cast<int>(ky.size() / 2);
  const auto at = [&](const Plane& p, int x, int y) {
    return p[static_cast<std::size_t>(std::clamp(y, 0, h - 1)) * static_cast<std::size_t>(w) +
             static_cast<std::size_t>(std::clamp(x, 0, w - 1))];
  };
  Plane rows(plane.size()), out(plane.size());
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      double s = 0;
      for (int i = -rx; i <= rx; ++i)
        s += kx[static_cast<std::size_t>(i + rx)] * at(plane, x + i, y);
      rows[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) +
           static_cast<std::size_t>(x)] = static_cast<float>(s);
    }
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      double s = 0;
      for (int i = -ry; i <= ry; ++i)
        s += ky[static_cast<std::size_t>(i + ry)] * at(rows, x, y + i);
      out[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)] =
          static_cast<float>(s);
    }
  return out;
}

// One opponent channel filtered by its contrast sensitivity (step 1 of the header): each
// Gaussian term separable, the 2-D kernel normalised to sum 1.
Plane csf_filtered(const Plane& plane, int w, int h, const std::array<double, 4>& ab, double ppd) {
  const int r = static_cast<int>(std::ceil(3 * std::sqrt(0.04 / (2 * kPi * kPi)) * ppd));
  Plane sum(plane.size(), 0.0f);
  double total = 0;
  for (int term = 0; term < 2; ++term) {
    const double a = ab[2 * term], b = ab[2 * term + 1];
    if (a == 0) continue;
    Kernel k(static_cast<std::size_t>(2 * r + 1));
    double k_sum = 0;
    for (int i = -r; i <= r; ++i) {
      const double x = i / ppd;
      k_sum += k[static_cast<std::size_t>(i + r)] = std::exp(-kPi * kPi * x * x / b);
    }
    const double scale = a * std::sqrt(kPi / b);
    total += scale * k_sum * k_sum;
    const Plane part = convolve(plane, w, h, k, k);
    for (std::size_t i = 0; i < sum.size(); ++i) sum[i] += static_cast<float>(scale * part[i]);
  }
  for (float& v : sum) v = static_cast<float>(v / total);
  return sum;
}

// Step 1: ΔE_c per pixel from the two images' filtered opponent planes.
Plane colour_errors(const std::array<Plane, 3>& ref, const std::array<Plane, 3>& test, int w, int h,
                    double ppd) {
  static constexpr std::array<std::array<double, 4>, 3> kCsf{
      {{1, 0.0047, 0, 1e-5}, {1, 0.0053, 0, 1e-5}, {34.1, 0.04, 13.5, 0.025}}};
  std::array<Plane, 3> fr, ft;
  for (int k = 0; k < 3; ++k) {
    fr[k] = csf_filtered(ref[k], w, h, kCsf[k], ppd);
    ft[k] = csf_filtered(test[k], w, h, kCsf[k], ppd);
  }
  const auto lab = [](const std::array<Plane, 3>& p, std::size_t i) {
    std::array<double, 3> rgb = xyz_to_rgb(ycxcz_to_xyz({p[0][i], p[1][i], p[2][i]}));
    for (double& c : rgb) c = std::clamp(c, 0.0, 1.0);
    return hunt_lab(rgb);
  };
  const double cmax = std::pow(hyab(hunt_lab({0, 1, 0}), hunt_lab({0, 0, 1})), kQc);
  const double knee = kPc * cmax;
  Plane out(ref[0].size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    const double e = std::pow(hyab(lab(fr, i), lab(ft, i)), kQc);
    out[i] = static_cast<float>(e < knee ? e * kPt / knee
                                         : kPt + (e - knee) / (cmax - knee) * (1 - kPt));
  }
  return out;
}

// The 1-D factors of the edge (first derivative) or point (second derivative) detector along
// x, normalised so that the 2-D kernel's positive weights sum to 1 and its negative to −1,
// and the Gaussian across it normalised to sum 1.
std::array<Kernel, 2> feature_kernels(double ppd, bool points) {
  const double sd = 0.5 * kFeatureWidth * ppd;
  const int r = static_cast<int>(std::ceil(3 * sd));
  Kernel along(static_cast<std::size_t>(2 * r + 1)), across(along.size());
  double positive = 0, negative = 0, gauss = 0;
  for (int i = -r; i <= r; ++i) {
    const double g = std::exp(-i * i / (2 * sd * sd));
    const double v = points ? (i * i / (sd * sd) - 1) * g : -i * g;
    along[static_cast<std::size_t>(i + r)] = v, across[static_cast<std::size_t>(i + r)] = g;
    (v > 0 ? positive : negative) += std::abs(v);
    gauss += g;
  }
  for (double& v : along) v /= v > 0 ? positive : negative;
  for (double& g : across) g /= gauss;
  return {along, across};
}

// ‖(f ⊛ K_x, f ⊛ K_y)‖ per pixel of the normalised achromatic plane.
Plane feature_magnitude(const Plane& y, int w, int h, const std::array<Kernel, 2>& k) {
  const Plane gx = convolve(y, w, h, k[0], k[1]), gy = convolve(y, w, h, k[1], k[0]);
  Plane out(y.size());
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = std::hypot(gx[i], gy[i]);
  return out;
}

// Step 2: ΔE_f per pixel.
Plane feature_errors(const Plane& ref_y, const Plane& test_y, int w, int h, double ppd) {
  const auto normalised = [](Plane p) {
    for (float& v : p) v = (v + 16) / 116;
    return p;
  };
  const Plane r = normalised(ref_y), t = normalised(test_y);
  const std::array<Kernel, 2> edge = feature_kernels(ppd, false),
                              point = feature_kernels(ppd, true);
  const Plane er = feature_magnitude(r, w, h, edge), et = feature_magnitude(t, w, h, edge);
  const Plane pr = feature_magnitude(r, w, h, point), pt = feature_magnitude(t, w, h, point);
  Plane out(r.size());
  for (std::size_t i = 0; i < out.size(); ++i) {
    const double d = std::max(std::abs(er[i] - et[i]), std::abs(pr[i] - pt[i]));
    out[i] = static_cast<float>(std::pow(d / std::numbers::sqrt2, kQf));
  }
  return out;
}

}  // namespace

std::vector<float> flip_errors(const LinearRgbImage& reference, const LinearRgbImage& test,
                               double ppd) {
  TL_CHECK(reference.width == test.width && reference.height == test.height &&
               reference.rgb.size() == test.rgb.size() &&
               reference.rgb.size() == 3 * static_cast<std::size_t>(reference.width) *
                                           static_cast<std::size_t>(reference.height),
           "FLIP compares two pictures of one size");
  const int w = reference.width, h = reference.height;
  if (w == 0 || h == 0) return {};
  const std::array<Plane, 3> ref = opponent_planes(reference), tst = opponent_planes(test);
  const Plane colour = colour_errors(ref, tst, w, h, ppd);
  const Plane features = feature_errors(ref[0], tst[0], w, h, ppd);
  std::vector<float> out(colour.size());
  for (std::size_t i = 0; i < out.size(); ++i)
    out[i] = static_cast<float>(std::pow(double(colour[i]), 1.0 - double(features[i])));
  return out;
}

}  // namespace tl
