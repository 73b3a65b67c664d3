// invariants.h — scalar invariants of a tensor and the eigenvalue mapping of the paper.
//
//   τ   = |λ1 − λ2|                                   maximum shear stress (Eq. 1, doubled
//                                                     as the paper writes it)
//   τ_R = |λ1 − λ2| / sqrt(λ1² + λ2² + A²)            relative shear, A > 0 (Eq. 1)
//   det = λ1·λ2,  trace = λ1 + λ2
//   F(λ) = a + σ·tanh(λ / λ_ref)                      eigenvalue mapping (Eq. 2), on the
//                                                     field's scale λ_ref (field_scale.h)
//
// A keeps τ_R finite at the zero tensor and sets the stress level below which a tensor
// counts as isotropic. F maps stresses of either sign into (a − |σ|, a + |σ|); it must stay
// positive (it scales frequencies and glyph radii), so a > |σ| is required.
#pragma once

#include "field/eigen2.h"

namespace tl {

struct Invariants {
  double tau = 0;
  double tau_r = 0;
  double det = 0;
  double trace = 0;
};

Invariants compute_invariants(const Eigen2& e, double A);

struct EigenvalueMapping {
  double a = 1.0;  // offset
  // Slope scale. 0.8: on the field scale λ̂ = ±1 (the 95th percentile of the stress) maps to
  // 0.39 and 1.61, a ratio of 4.1 — Eq. 5 and glyph shapes read at a glance (0.5 gave 2.1).
  double sigma = 0.8;
  // The field's stress level (field_scale.h): F sees λ̂ = λ / λ_ref. Not a scene key of the
  // mapping: the pipeline sets it from the field's scale in every mapping it uses.
  double lambda_ref = 1.0;

  double operator()(double lambda) const;
  // Throws InputError (with `where` as the place) unless a > |σ| and both are finite.
  void validate(const char* where) const;
};

// Throws InputError unless A is finite and positive.
void validate_relative_shear_constant(double A, const char* where);

}  // namespace tl
