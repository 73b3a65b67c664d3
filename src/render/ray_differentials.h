// ray_differentials.h — image-space derivatives of texture coordinates at a hit, and the
// pattern frequencies η of the paper (Eq. 3, Eq. 5).
//
// At a hit p on a triangle with normal n, the offset rays are intersected with the tangent
// plane (t = (n·p − n·o′)/(n·d′)), giving dp/dx, dp/dy. The triangle's (s, t) Jacobian
// (dp/ds, dp/dt from its three vertices) turns them into (ds/dx, dt/dx, ds/dy, dt/dy) by least
// squares (pbrt's normal equations); a degenerate or non-finite system gives zeros.
//   η_s = √((ds/dx)² + (ds/dy)²),   η_t = √((dt/dx)² + (dt/dy)²)                     (Eq. 3)
//   with eigenvalue encoding: η_s·λ̃1, η_t·λ̃2, λ̃ = F(λ) the mapped eigenvalues        (Eq. 5)
// For an orthographic camera looking straight at the plane these are exact.
#pragma once

#include "field/vec.h"
#include "render/camera.h"

namespace tl {

struct SurfaceDerivatives {
  double ds_dx = 0, ds_dy = 0, dt_dx = 0, dt_dy = 0;
};

struct TriangleSt {
  Vec3 p[3];
  Vec2 st[3];
};

// dp/dx, dp/dy at hit point `p` with normal `n` from the offset rays; false when an offset ray
// is parallel to the plane.
bool hit_differentials(const RayWithDifferentials& rays, Vec3 p, Vec3 n, Vec3& dpdx, Vec3& dpdy);

SurfaceDerivatives st_derivatives(const TriangleSt& tri, Vec3 dpdx, Vec3 dpdy);

struct Eta {
  double s = 0, t = 0;
};

// Eq. 3; with eigenvalue encoding pass the mapped eigenvalues (Eq. 5), else 1 and 1.
Eta pattern_frequency(const SurfaceDerivatives& d, double mapped_lambda1 = 1.0,
                      double mapped_lambda2 = 1.0);

}  // namespace tl
