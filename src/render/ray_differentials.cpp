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

StJacobian st_jacobian(const TriangleSt& tri) {
  // dp/ds, dp/dt of the triangle (pbrt's form).
  const Vec2 d02 = tri.st[0] - tri.st[2], d12 = tri.st[1] - tri.st[2];
  const Vec3 dp02 = tri.p[0] - tri.p[2], dp12 = tri.p[1] - tri.p[2];
  const double det = d02.x * d12.y - d02.y * d12.x;
  StJacobian j;
  if (det == 0 || !std::isfinite(det)) return j;
  j.dpds = (1.0 / det) * (d12.y * dp02 - d02.y * dp12);
  j.dpdt = (1.0 / det) * (d02.x * dp12 - d12.x * dp02);
  // Least squares [dpds dpdt]·(ds, dt)ᵀ = dpdx by the normal equations.
  j.a = dot(j.dpds, j.dpds), j.b = dot(j.dpds, j.dpdt), j.c = dot(j.dpdt, j.dpdt);
  j.det = j.a * j.c - j.b * j.b;
  j.valid = j.det != 0 && std::isfinite(j.det);
  return j;
}

SurfaceDerivatives st_derivatives(const StJacobian& j, Vec3 dpdx, Vec3 dpdy) {
  SurfaceDerivatives out;
  if (!j.valid) return out;
  const auto solve = [&](Vec3 dp, double& ds, double& dt) {
    const double r1 = dot(j.dpds, dp), r2 = dot(j.dpdt, dp);
    ds = (j.c * r1 - j.b * r2) / j.det;
    dt = (j.a * r2 - j.b * r1) / j.det;
    if (!std::isfinite(ds) || !std::isfinite(dt)) ds = dt = 0;
  };
  solve(dpdx, out.ds_dx, out.dt_dx);
  solve(dpdy, out.ds_dy, out.dt_dy);
  return out;
}

SurfaceDerivatives st_derivatives(const TriangleSt& tri, Vec3 dpdx, Vec3 dpdy) {
  return st_derivatives(st_jacobian(tri), dpdx, dpdy);
}

}  // namespace tl
