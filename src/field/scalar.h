// scalar.h — the one vocabulary of tensor scalars (Eq. 1), used by every stage that reads a
// scalar: refinement criteria (segmentation), colour layers, glyph colour, blur and opacity,
// colour ranges, and the JSON readers of scene and segmentation parameters.
//
//   name       value
//   lambda1    λ1, the major eigenvalue
//   lambda2    λ2, the minor eigenvalue
//   tau        τ = |λ1 − λ2|
//   tauR       τ_R = |λ1 − λ2| / √(λ1² + λ2² + A²)
//   det        λ1·λ2
//   trace      λ1 + λ2
//   von_mises  √(λ1² − λ1λ2 + λ2²), the von Mises stress in plane stress (σ3 = 0)
//   tresca     max(|λ1 − λ2|, |λ1|, |λ2|), Tresca's equivalent stress (2·the largest shear)
//              in plane stress: the out-of-plane σ3 = 0 takes part in the largest difference
//   max_principal      λ1, the larger in-plane principal stress, signed (the engineer's name
//                      for λ1; σ3 = 0 is not compared, so an all-compressed point is negative)
//   max_abs_principal  the principal stress of larger magnitude, with its sign (λ1 if
//                      |λ1| ≥ |λ2|, else λ2): where a part is compressed it is negative
//   hydrostatic        (λ1 + λ2) / 2, the mean of the two in-plane principal stresses (the
//                      2-D mean; the 3-D hydrostatic stress of plane stress is (λ1 + λ2) / 3)
//
//   Scalar s;
//   if (parse_scalar("tauR", s)) v = scalar_value(s, tensor, A);
#pragma once

#include <string>
#include <vector>

#include "field/eigen2.h"
#include "field/invariants.h"
#include "field/tensor2.h"

namespace tl {

enum class Scalar {
  kLambda1,
  kLambda2,
  kTau,
  kTauR,
  kDet,
  kTrace,
  kVonMises,
  kTresca,
  kMaxPrincipal,
  kMaxAbsPrincipal,
  kHydrostatic,
};

const char* to_string(Scalar s);
bool parse_scalar(const std::string& text, Scalar& out);
// Every name of the table above, in enum order (for "expected one of …" messages).
const std::vector<std::string>& scalar_names();

// The power of stress a scalar carries: 0 for τ_R (a pure number), 2 for det, 1 for the others.
// A scalar of power k scales by c^k when the stresses do.
int stress_power(Scalar s);

// Whether a scalar takes both signs (a diverging map centres it on zero): the eigenvalues,
// det, trace, max_principal, max_abs_principal and hydrostatic; τ, τ_R, von Mises and Tresca
// are never negative.
bool is_signed(Scalar s);

double scalar_value(Scalar s, const Eigen2& e, const Invariants& inv);
// The same from a tensor, with A of Eq. 1.
double scalar_value(Scalar s, const SymTensor2& t, double relative_shear_constant);

}  // namespace tl
