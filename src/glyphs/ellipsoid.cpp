#include "glyphs/ellipsoid.h"

#include "glyphs/superquadric.h"

#include <cmath>

namespace tl {

EllipsoidFrame frame_of(const Ellipsoid& e) {
  EllipsoidFrame f;
  f.glyph = &e;
  for (int k = 0; k < 3; ++k) f.inv_radius[k] = 1 / e.radius[k];
  return f;
}

bool inside_clip(const EllipsoidFrame& f, Vec3 p) {
  if (!f.clip) return true;
  bool inside = false;  // crossings of the ray from p towards +x
  for (const auto& [a, b] : *f.clip)
    if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y))
      inside = !inside;
  return inside;
}

bool intersect(const Ellipsoid& e, Vec3 origin, Vec3 direction, double t_min, double t_max,
               EllipsoidHit& hit) {
  return intersect(frame_of(e), origin, direction, t_min, t_max, hit);
}

bool intersect(const EllipsoidFrame& f, Vec3 origin, Vec3 direction, double t_min, double t_max,
               EllipsoidHit& hit) {
  const Ellipsoid& e = *f.glyph;
  if (e.superquadric_alpha > 0)
    return intersect_superquadric(e, origin, direction, t_min, t_max, hit);
  const Vec3 rel = origin - e.centre;
  const double* inv_r = f.inv_radius;
  double o[3], d[3];
  for (int k = 0; k < 3; ++k) {
    o[k] = dot(e.axis[k], rel) * inv_r[k];
    d[k] = dot(e.axis[k], direction) * inv_r[k];
  }
  const double a = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
  const double b = 2 * (o[0] * d[0] + o[1] * d[1] + o[2] * d[2]);
  const double c = o[0] * o[0] + o[1] * o[1] + o[2] * o[2] - 1;
  const double disc = b * b - 4 * a * c;
  if (!(a > 0) || disc < 0) return false;
  const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
  double t0 = q / a, t1 = q != 0 ? c / q : t0;
  if (t0 > t1) std::swap(t0, t1);
  double t = t0;
  if (!(t > t_min && t < t_max)) {
    t = t1;
    if (!(t > t_min && t < t_max)) return false;
  }
  const Vec3 p = rel + t * direction;
  Vec3 n{0, 0, 0};
  for (int k = 0; k < 3; ++k) n = n + (dot(e.axis[k], p) * inv_r[k] * inv_r[k]) * e.axis[k];
  hit.t = t;
  hit.normal = normalized(n);
  return true;
}

Vec3 half_extent(const Ellipsoid& e) {
  double h[3];
  for (int i = 0; i < 3; ++i) {
    double s = 0;
    for (int k = 0; k < 3; ++k) {
      const double c = (i == 0 ? e.axis[k].x : i == 1 ? e.axis[k].y : e.axis[k].z) * e.radius[k];
      s += e.superquadric_alpha > 0 ? std::abs(c) : c * c;  // a box: the sum of |R_ik r_k|
    }
    h[i] = e.superquadric_alpha > 0 ? s : std::sqrt(s);
  }
  return {h[0], h[1], h[2]};
}

}  // namespace tl
