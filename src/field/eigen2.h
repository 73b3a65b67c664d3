// eigen2.h — closed-form eigen analysis of a symmetric 2×2 tensor.
//
// With m = (xx + yy)/2, α = (xx − yy)/2, β = xy and r = hypot(α, β):
//   λ1 = m + r ≥ λ2 = m − r,   major eigenvector at angle θ = ½·atan2(β, α).
// hypot and atan2 keep this stable as λ1 → λ2 (no cancellation inside a square root, no
// division by the eigenvalue gap). At an exactly isotropic tensor every direction is an
// eigenvector; we return θ = 0 and flag it.
//
// Example: {xx = 3, xy = 1, yy = 3} → λ1 = 4, λ2 = 2, major = (1, 1)/√2.
#pragma once

#include "field/tensor2.h"
#include "field/vec.h"

namespace tl {

struct Eigen2 {
  double lambda1 = 0;      // major eigenvalue, λ1 ≥ λ2
  double lambda2 = 0;      // minor eigenvalue
  Vec2 major;              // unit eigenvector of λ1 (sign arbitrary: eigenvectors are lines)
  Vec2 minor;              // unit eigenvector of λ2, major rotated by +90°
  bool isotropic = false;  // λ1 == λ2 exactly: the eigenvectors are arbitrary

  bool operator==(const Eigen2&) const = default;
};

Eigen2 eigen_decompose(const SymTensor2& t);

// The same analysis without trigonometry, for the renderer's samples: r = √(α² + β²), and the
// major eigenvector from the half-angle formulas of cos 2θ = α/r, sin 2θ = β/r:
//   α ≥ 0: cos θ = √((1 + cos 2θ)/2), sin θ = sin 2θ / (2 cos θ)
//   α < 0: sin θ = ±√((1 − cos 2θ)/2) (the sign of β), cos θ = sin 2θ / (2 sin θ)
// (the branch keeps the divisor ≥ √½). The eigenvalues and vectors agree with
// eigen_decompose to a few ulps (tested), not bit for bit, with the same orientation
// (cos θ ≥ 0, sin θ of β's sign, θ in (−π/2, π/2] as atan2 gives it).
// Example: {xx = 3, xy = 1, yy = 3}: α = 0, β = 1, r = 1 → cos θ = √½, sin θ = √½.
Eigen2 eigen_decompose_fast(const SymTensor2& t);

}  // namespace tl
