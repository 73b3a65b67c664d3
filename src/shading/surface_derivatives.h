// surface_derivatives.h — how fast a pattern's coordinates change across the image, and the
// pattern frequencies η of the paper (Eq. 3, Eq. 5) that follow from it. The renderer computes
// the derivatives from ray differentials (render/ray_differentials.h); patterns read them.
//   η_s = √((ds/dx)² + (ds/dy)²),   η_t = √((dt/dx)² + (dt/dy)²)                     (Eq. 3)
//   with eigenvalue encoding: η_s·λ̃1, η_t·λ̃2, λ̃ = F(λ) the mapped eigenvalues        (Eq. 5)
//
//   SurfaceDerivatives d{0.01, 0, 0, 0.02};   // s grows along x, t along y (per pixel)
//   Eta eta = pattern_frequency(d);           // {0.01, 0.02}: 100 and 50 px per unit of s, t
#pragma once

namespace tl {

struct SurfaceDerivatives {
  double ds_dx = 0, ds_dy = 0, dt_dx = 0, dt_dy = 0;
};

struct Eta {
  double s = 0, t = 0;
};

// Eq. 3; with eigenvalue encoding pass the mapped eigenvalues (Eq. 5), else 1 and 1.
Eta pattern_frequency(const SurfaceDerivatives& d, double mapped_lambda1 = 1.0,
                      double mapped_lambda2 = 1.0);

}  // namespace tl
