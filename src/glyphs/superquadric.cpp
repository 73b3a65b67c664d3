#include "glyphs/superquadric.h"

#include <algorithm>
#include <cmath>

namespace tl {

double superquadric_alpha(double lambda1, double lambda2, double sharpness) {
  const double m = std::abs(lambda1) + std::abs(lambda2);
  if (!(m > 0)) return 1;  // the zero tensor: round
  const double a = std::abs(std::abs(lambda1) - std::abs(lambda2)) / m;
  const double k = lambda1 * lambda2 >= 0 ? 1.0 : 3.0;
  return std::clamp(k * std::pow(1 - a, sharpness), kSuperquadricMinAlpha, kSuperquadricMaxAlpha);
}

double superquadric_implicit(double x, double y, double z, double alpha) {
  const double q = 2 / alpha;
  const double s = std::pow(std::abs(x), q) + std::pow(std::abs(y), q);
  return std::pow(s, alpha) + z * z - 1;
}

double superquadric_gauge(double x, double y, double alpha) {
  const double q = 2 / alpha;
  return std::pow(std::pow(std::abs(x), q) + std::pow(std::abs(y), q), alpha / 2);
}

bool intersect_superquadric(const Ellipsoid& e, Vec3 origin, Vec3 direction, double t_min,
                            double t_max, EllipsoidHit& hit) {
  const Vec3 rel = origin - e.centre;
  double o[3], d[3];
  for (int k = 0; k < 3; ++k) {
    o[k] = dot(e.axis[k], rel) / e.radius[k];
    d[k] = dot(e.axis[k], direction) / e.radius[k];
  }
  // Clip to the unit box (slabs).
  double t0 = t_min, t1 = t_max;
  for (int k = 0; k < 3; ++k) {
    if (d[k] == 0) {
      if (std::abs(o[k]) > 1) return false;
      continue;
    }
    double a = (-1 - o[k]) / d[k], b = (1 - o[k]) / d[k];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a), t1 = std::min(t1, b);
  }
  if (!(t0 < t1)) return false;
  const double alpha = e.superquadric_alpha;
  const auto g = [&](double t) {
    return superquadric_implicit(o[0] + t * d[0], o[1] + t * d[1], o[2] + t * d[2], alpha);
  };
  // The first change of sign after t0 (outside → inside, or inside → outside for a ray that
  // starts in the glyph), then bisection. t0 itself is excluded as a hit (t > t_min).
  constexpr int kSteps = 256;
  double ta = t0, ga = g(t0);
  const bool start_inside = ga < 0;
  double tb = t0;
  bool found = false;
  for (int i = 1; i <= kSteps; ++i) {
    tb = t0 + (t1 - t0) * i / kSteps;
    const double gb = g(tb);
    if ((gb < 0) != start_inside) {
      found = true;
      break;
    }
    ta = tb, ga = gb;
  }
  if (!found) return false;
  for (int i = 0; i < 60; ++i) {
    const double tm = 0.5 * (ta + tb);
    if (tm <= ta || tm >= tb) break;
    if ((g(tm) < 0) == start_inside)
      ta = tm;
    else
      tb = tm;
  }
  const double t = start_inside ? tb : ta;  // the side of the root outside the glyph
  if (!(t > t_min && t < t_max)) return false;
  // ∇f in the frame, then back to the world (the frame's coordinates are axis·p / radius).
  const double x = o[0] + t * d[0], y = o[1] + t * d[1], z = o[2] + t * d[2];
  const double q = 2 / alpha;
  const double s = std::pow(std::abs(x), q) + std::pow(std::abs(y), q);
  const double outer = s > 0 ? alpha * std::pow(s, alpha - 1) * q : 0;
  const auto part = [&](double c) {
    return c == 0 ? 0.0 : outer * std::copysign(std::pow(std::abs(c), q - 1), c);
  };
  const double grad[3] = {part(x), part(y), 2 * z};
  Vec3 n{0, 0, 0};
  for (int k = 0; k < 3; ++k) n = n + (grad[k] / e.radius[k]) * e.axis[k];
  if (!(length(n) > 0) || !std::isfinite(length(n))) n = e.axis[2];  // a cusp: face up
  hit.t = t;
  hit.normal = normalized(n);
  return true;
}

}  // namespace tl
