// ray_differentials.h — image-space derivatives of texture coordinates at a hit (the pattern
// frequencies η of Eq. 3 and Eq. 5 that follow from them are shading's:
// shading/surface_derivatives.h).
//
// At a hit p on a triangle with normal n, the offset rays are intersected with the tangent
// plane (t = (n·p − n·o′)/(n·d′)), giving dp/dx, dp/dy. The triangle's (s, t) Jacobian
// (dp/ds, dp/dt from its three vertices) turns them into (ds/dx, dt/dx, ds/dy, dt/dy) by least
// squares (pbrt's normal equations); a degenerate or non-finite system gives zeros.
// For an orthographic camera looking straight at the plane these are exact.
#pragma once

#include <cmath>

#include "field/vec.h"
#include "render/camera.h"
#include "shading/surface_derivatives.h"

namespace tl {

struct TriangleSt {
  Vec3 p[3];
  Vec2 st[3];
};

// dp/dx, dp/dy at hit point `p` with normal `n` from the offset rays; false when an offset ray
// is parallel to the plane. Inline: out of line, p and n went through the stack as 8-byte stores
// read back as 16-byte loads, a stall that was a sixth of the gather's own time (Fig. 4c).
inline bool hit_differentials(const RayWithDifferentials& rays, Vec3 p, Vec3 n, Vec3& dpdx,
                              Vec3& dpdy) {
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

SurfaceDerivatives st_derivatives(const TriangleSt& tri, Vec3 dpdx, Vec3 dpdy);

// The same in two steps: the triangle's part (dp/ds, dp/dt and its normal equations), which
// samples on one triangle share, and the sample's; the composition is st_derivatives, bit for
// bit.
struct StJacobian {
  Vec3 dpds, dpdt;
  double a = 0, b = 0, c = 0, det = 0;  // dpds·dpds, dpds·dpdt, dpdt·dpdt, a·c − b²
  bool valid = false;                   // false: a degenerate triangle (derivatives zero)
};
StJacobian st_jacobian(const TriangleSt& tri);
SurfaceDerivatives st_derivatives(const StJacobian& j, Vec3 dpdx, Vec3 dpdy);

}  // namespace tl
