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

}  // namespace tl
