#include "render/ray_differentials.h"

#include <cmath>

namespace tl {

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
  // The 2 × 2 normal equations for dp/dx and dp/dy: the four numerators first, then their four
  // divisions by det as one loop (one vector division where the instruction set has four lanes;
  // the same bits as four scalar ones).
  const double r1x = dot(j.dpds, dpdx), r2x = dot(j.dpdt, dpdx);
  const double r1y = dot(j.dpds, dpdy), r2y = dot(j.dpdt, dpdy);
  const double numerator[4] = {j.c * r1x - j.b * r2x, j.a * r2x - j.b * r1x, j.c * r1y - j.b * r2y,
                               j.a * r2y - j.b * r1y};
  double q[4];
  for (int k = 0; k < 4; ++k) q[k] = numerator[k] / j.det;
  if (std::isfinite(q[0]) && std::isfinite(q[1])) out.ds_dx = q[0], out.dt_dx = q[1];
  if (std::isfinite(q[2]) && std::isfinite(q[3])) out.ds_dy = q[2], out.dt_dy = q[3];
  return out;
}

SurfaceDerivatives st_derivatives(const TriangleSt& tri, Vec3 dpdx, Vec3 dpdy) {
  return st_derivatives(st_jacobian(tri), dpdx, dpdy);
}

}  // namespace tl
