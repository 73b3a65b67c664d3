#include "post/scalar_blur.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace tl {
namespace {

// The scalar of a pixel's data channels (its centre sample), through the same function the
// colour layers use.
double film_scalar(Scalar s, const FilmPixel& p) {
  Eigen2 e;
  e.lambda1 = p.lambda1, e.lambda2 = p.lambda2;
  Invariants inv;
  inv.tau = p.tau, inv.tau_r = p.tau_r;
  inv.det = static_cast<double>(p.lambda1) * p.lambda2;
  inv.trace = static_cast<double>(p.lambda1) + p.lambda2;
  return scalar_value(s, e, inv);
}

// One separable pass along x (dx = 1) or y (dy = 1): out = Gaussian gather of `in` with each
// pixel's own σ; taps outside the image are skipped, taps outside the buffer cannot occur
// because the buffer holds the halo (or ends at the image border).
void pass(const FilmBand& film, const std::vector<float>& sigma, const std::vector<float>& in,
          std::vector<float>& out, int dx, int dy, int image_width, int image_height) {
  const PixelRect& r = film.rect;
  tbb::parallel_for(r.y0, r.y1, [&](int y) {
    for (int x = r.x0; x < r.x1; ++x) {
      const std::size_t i = film.index(x, y);
      const double s = sigma[i];
      if (s < 0.05) {
        for (int c = 0; c < 4; ++c) out[4 * i + c] = in[4 * i + c];
        continue;
      }
      const int reach = static_cast<int>(std::ceil(3 * s));
      double acc[4] = {0, 0, 0, 0}, total = 0;
      for (int k = -reach; k <= reach; ++k) {
        const int xx = x + k * dx, yy = y + k * dy;
        if (xx < 0 || yy < 0 || xx >= image_width || yy >= image_height) continue;
        if (!r.contains(xx, yy)) continue;  // beyond the halo: only at the image border
        const double w = std::exp(-0.5 * (k * k) / (s * s));
        const std::size_t j = film.index(xx, yy);
        for (int c = 0; c < 4; ++c) acc[c] += w * in[4 * j + c];
        total += w;
      }
      for (int c = 0; c < 4; ++c) out[4 * i + c] = static_cast<float>(acc[c] / total);
    }
  });
}

}  // namespace

double ScalarWeight::operator()(const FilmPixel& p) const {
  if (p.cell_id == kNoCell) return 0;
  const double v = film_scalar(scalar, p);
  const double w = hi > lo ? std::clamp((v - lo) / (hi - lo), 0.0, 1.0) : 0.5;
  return invert ? 1 - w : w;
}

int halo_px(const BlurParams& p) {
  return static_cast<int>(std::ceil(3 * p.radius_px)) + 1;
}

void blur_by_scalar(FilmBand& film, const BlurParams& params, int image_width, int image_height) {
  const std::size_t n = film.pixels.size();
  std::vector<float> sigma(n), a(4 * n), b(4 * n);
  for (std::size_t i = 0; i < n; ++i) {
    const FilmPixel& p = film.pixels[i];
    sigma[i] = static_cast<float>(params.radius_px * params.weight(p));
    a[4 * i] = p.r, a[4 * i + 1] = p.g, a[4 * i + 2] = p.b, a[4 * i + 3] = p.a;
  }
  pass(film, sigma, a, b, 1, 0, image_width, image_height);
  pass(film, sigma, b, a, 0, 1, image_width, image_height);
  for (std::size_t i = 0; i < n; ++i) {
    FilmPixel& p = film.pixels[i];
    p.r = a[4 * i], p.g = a[4 * i + 1], p.b = a[4 * i + 2], p.a = a[4 * i + 3];
  }
}

void opacity_by_scalar(FilmBand& film, const OpacityParams& params) {
  for (FilmPixel& p : film.pixels) {
    if (p.cell_id == kNoCell) continue;
    const float k = static_cast<float>(1 - params.strength * params.weight(p));
    p.r *= k, p.g *= k, p.b *= k, p.a *= k;
  }
}

}  // namespace tl
