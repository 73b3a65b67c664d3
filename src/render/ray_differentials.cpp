#include "render/ray_differentials.h"

#include <cmath>

namespace tl {

bool hit_differentials(const RayWithDifferentials& rays, Vec3 p, Vec3 n, Vec3& dpdx, Vec3& dpdy) {
  const double d = dot(n, p);
  const auto on_plane = [&](const Ray& r, Vec3& out) {
    const double denom = dot(n, r.direction);
    if (denom == 0 || !std::isfinite(denom)) return false;
    const double t = (d - dot(n, r.origin)) / denom;
    out = r.origin + t * r.direction;
    return std::isfinite(t);
  };
  Vec3 px, py;
  if (!on_plane(rays.dx, px) || !on_plane(rays.dy, py)) return false;
  dpdx = px - p;
  dpdy = py - p;
  return true;
}

SurfaceDerivatives st_derivatives(const TriangleSt& tri, Vec3 dpdx, Vec3 dpdy) {
  // dp/ds, dp/dt of the triangle (pbrt's form).
  const Vec2 d02 = tri.st[0] - tri.st[2], d12 = tri.st[1] - tri.st[2];
  const Vec3 dp02 = tri.p[0] - tri.p[2], dp12 = tri.p[1] - tri.p[2];
  const double det = d02.x * d12.y - d02.y * d12.x;
  SurfaceDerivatives out;
  if (det == 0 || !std::isfinite(det)) return out;
  const Vec3 dpds = (1.0 / det) * (d12.y * dp02 - d02.y * dp12);
  const Vec3 dpdt = (1.0 / det) * (d02.x * dp12 - d12.x * dp02);
  // Least squares [dpds dpdt]·(ds, dt)ᵀ = dpdx by the normal equations.
  const double a = dot(dpds, dpds), b = dot(dpds, dpdt), c = dot(dpdt, dpdt);
  const double inv = a * c - b * b;
  if (inv == 0 || !std::isfinite(inv)) return out;
  const auto solve = [&](Vec3 dp, double& ds, double& dt) {
    const double r1 = dot(dpds, dp), r2 = dot(dpdt, dp);
    ds = (c * r1 - b * r2) / inv;
    dt = (a * r2 - b * r1) / inv;
    if (!std::isfinite(ds) || !std::isfinite(dt)) ds = dt = 0;
  };
  solve(dpdx, out.ds_dx, out.dt_dx);
  solve(dpdy, out.ds_dy, out.dt_dy);
  return out;
}

}  // namespace tl
