// stripe_phase.h — one stripe phase on the whole triangulated domain per eigenvector field
// (Knöppel, Crane, Pinkall, Schröder, "Stripe patterns on surfaces", ACM TOG 34(4), 2015),
// so that textures are continuous across every cell side and follow the field everywhere.
// Not yet used by the renderer: the shading of issue 12 will read it in place of the cells' (s, t).
//
// The lines of constant phase of the major field's stripes follow the major eigenvector, so the
// phase grows along the minor one: X = e_minor (X = e_major for the minor field's stripes). X is
// a line field (X and −X are the same), stored per vertex as the eigen analysis gives it.
//   1. Per edge ij: s_ij = sign⟨X_i, X_j⟩ (−1: the edge crosses the sheet of the line field) and
//      ω_ij = ν/2·(⟨e_ij, X_i⟩ + s_ij⟨e_ij, X_j⟩), e_ij = p_j − p_i, ν = 2π / period.
//   2. ψ_i ∈ ℂ per vertex minimises Σ w_ij |M_ij ψ_j − e^{iω_ij} ψ_i|² with M_ij the identity
//      (s = +1) or complex conjugation (s = −1), w_ij the cotangent weights of the triangles
//      that are not branch triangles, under Σ A_i |ψ_i|² = 1 (lumped vertex areas): the smallest
//      eigenvector of A ψ = λ B ψ as a 2n × 2n real problem, by inverse iteration on a sparse
//      Cholesky factor of A + εB.
//   3. Per edge the phase difference that agrees with ψ at both ends, ω̃_ij = ω_ij +
//      wrap(arg M_ij ψ_j − arg ψ_i − ω_ij); per triangle corner phases from its first vertex
//      along those edges, so the phase is linear in each triangle and agrees along a shared edge
//      with the neighbour's up to a whole number of periods and a sign (the line field has no
//      orientation) — an even stripe profile is continuous there.
// Branch triangles (the line field turns by π around them: a degenerate point inside) and
// triangles around a zero of ψ (where stripes fork as the frequency changes) are marked; the
// paper's per-sample correction inside them is not implemented yet.
//
//   StripePhase major = solve_stripe_phase(field, {EigenField::kMajor, 0.05});
//   double phi = phase_at(major, triangle, bary);   // radians; stripe centres at 2πk
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "field/tensor_field.h"
#include "topology/eigen_field.h"

namespace tl {

struct StripePhaseParams {
  EigenField field = EigenField::kMajor;  // whose stripes: iso-phase lines follow this field
  double period = 0.05;                   // stripe period in world units (> 0)
  int iterations = 40;                    // inverse iterations (hard limit 1000)
};

enum class PhaseTriangle : uint8_t { kRegular, kBranch, kFork };

struct StripePhase {
  EigenField field = EigenField::kMajor;
  double frequency = 0;   // ν, radians per world unit
  double eigenvalue = 0;  // λ of the solve (0 for a field the phase can follow exactly)
  std::vector<std::array<double, 3>> corner_phase;  // per field triangle, radians
  std::vector<PhaseTriangle> kind;                  // per field triangle
};

// Throws InputError for an impossible period or iteration count.
StripePhase solve_stripe_phase(const TensorField2& field, const StripePhaseParams& params);

// The phase (radians) at barycentric coordinates `bary` of field triangle `triangle`.
inline double phase_at(const StripePhase& phase, uint32_t triangle,
                       const std::array<double, 3>& bary) {
  const auto& c = phase.corner_phase[triangle];
  return bary[0] * c[0] + bary[1] * c[1] + bary[2] * c[2];
}

}  // namespace tl
