// stripe_phase.h — one stripe phase on the whole triangulated domain per eigenvector field
// (Knöppel, Crane, Pinkall, Schröder, "Stripe patterns on surfaces", ACM TOG 34(4), 2015),
// so that textures are continuous across every cell side and follow the field everywhere.
//
// The lines of constant phase of the major field's stripes follow the major eigenvector, so the
// phase grows along the minor one: X = e_minor (X = e_major for the minor field's stripes). X is
// a line field (X and −X are the same).
//   0. X is oriented along a breadth-first tree of the mesh's edges (each vertex agrees with the
//      vertex it was reached from), so that it flips sign only across a cut from each degenerate
//      point, never at random.
//   1. Per edge ij: s_ij = sign⟨X_i, X_j⟩ (−1: the edge crosses the cut) and
//      ω_ij = ½(ν_i⟨e_ij, X_i⟩ + s_ij ν_j⟨e_ij, X_j⟩), e_ij = p_j − p_i, ν_i = 2π / period times
//      the vertex's frequency scale (Eq. 5; 1 without it).
//   2. ψ_i ∈ ℂ per vertex minimises Σ w_ij |M_ij ψ_j − e^{iω_ij} ψ_i|² with M_ij the identity
//      (s = +1) or complex conjugation (s = −1), w_ij the cotangent weights of the triangles
//      that are not branch triangles, under Σ A_i |ψ_i|² = 1 (lumped vertex areas): the smallest
//      eigenvector of A ψ = λ B ψ as a 2n × 2n real problem, by inverse iteration on a sparse
//      Cholesky factor of A + σB; then relaxed towards |ψ_i| = 1 (the eigenvector fades where
//      the field is hard to follow, and its phase drifts there; see the .cpp). Above
//      `direct_below` vertices the problem is first restricted to aggregates of neighbouring
//      vertices (level by level) and solved there, then prolonged and smoothed.
//   3. Per edge the phase difference that agrees with ψ at both ends, ω̃_ij = ω_ij +
//      wrap(arg M_ij ψ_j − arg ψ_i − ω_ij); per vertex one real phase Φ_i (arg ψ_i plus whole
//      periods) lifted along the same tree, Φ_j = Φ_i + ω̃_ij.
//   4. Per triangle, corner phases, so the phase is linear there (plus the corrections below):
//      kRegular — the vertex phases themselves where they agree with the edges (then both
//        triangles beside an edge interpolate the same two numbers: the phase is continuous);
//        along the cut of a fork the edges and the tree disagree by whole periods, and the
//        triangle takes the phases of its first corner plus the edge differences instead (the
//        phase jumps by whole periods across one of its sides: invisible to a periodic pattern);
//      kFork — ψ has a zero inside (the differences add up to ±2π around it: a stripe ends, as
//        it must where the spacing changes): the paper's per-sample correction, a whole turn
//        n·θ(b) of a piecewise-linear angle θ about the centroid added to corner phases shifted
//        by −2πn/3 per corner, so the phase agrees with all three neighbours (up to whole
//        periods) and the stripe fork is drawn inside the triangle;
//      kBranch — a degenerate point inside (X turns by π around it; no weight in the energy).
//        No single phase fits all three sides; each third of the triangle nearest a corner takes
//        the phase continued from that corner along its two sides, so the pattern meets every
//        neighbour (an even profile is continuous) and changes only on the three short segments
//        from the centroid to the sides' midpoints.
//   Across the cut of step 0 the phase changes sign (Φ → −Φ): patterns even in the phase do not
//   see it.
//
//   StripePhase major = solve_stripe_phase(field, {EigenField::kMajor, 0.05});
//   PhaseSample s = sample_phase(major, field.mesh, triangle, bary);  // radians, rad per unit
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "field/tensor_field.h"
#include "phase/subdivided_mesh.h"
#include "topology/eigen_field.h"

namespace tl {

struct StripePhaseParams {
  EigenField field = EigenField::kMajor;  // whose stripes: iso-phase lines follow this field
  double period = 0.05;                   // stripe period in world units (> 0)
  int iterations = 40;                    // inverse iterations (hard limit 1000)
  int relaxation = 30;                    // steps towards |ψ| = 1 after them (0 to 1000)
  // Meshes of more vertices are solved on coarser levels of aggregates and smoothed back up
  // (see the .cpp); at most this many are factored directly.
  std::size_t direct_below = 5000;
  int sweeps = 30;  // smoothing sweeps per level on the way back up (0 to 1000)
  // Eq. 5 through the solve: the target frequency at vertex i is ν·frequency_scale[i] (the
  // pipeline gives F_ref / F(λ̂), so compression — small F — is dense), so the stripes' spacing
  // itself follows it; empty: ν everywhere.
  std::vector<double> frequency_scale = {};
  // Solved on the field's triangles each cut into subdivision² (phase/subdivided_mesh.h), the
  // tensors and frequency scales interpolated: 1 to 64; the pipeline chooses it so that an
  // edge is at most a quarter of the period (stripe_phase_subdivision).
  int subdivision = 1;
};

enum class PhaseTriangle : uint8_t { kRegular, kBranch, kForkPositive, kForkNegative };

// The phases of a branch triangle continued from each of its corners (phase[c][k]: at corner k,
// continued from corner c).
struct BranchPhases {
  uint32_t triangle = 0;
  std::array<std::array<double, 3>, 3> phase{};
  bool operator==(const BranchPhases&) const = default;
};

struct StripePhase {
  EigenField field = EigenField::kMajor;
  double frequency = 0;           // ν, radians per world unit
  double eigenvalue = 0;          // λ of the solve (0 for a field the phase can follow exactly)
  bool frequency_scaled = false;  // solved with a frequency scale (Eq. 5 is in the phase)
  // Eq. 5: the mapped eigenvalue F_ref at which the phase runs at ν (frequency_scale = F_ref / F).
  // Chosen with the scale by phase_setup (phase_setup.h), not solved, not cached.
  double frequency_reference = 1;
  int subdivision = 1;  // solved on field triangles cut into subdivision² (subdivided_mesh.h)
  // Per triangle of the mesh solved on: field triangle T's sub-triangles at T·subdivision² +
  // their local number (subdivided_mesh.h).
  std::vector<std::array<double, 3>> corner_phase;  // radians
  std::vector<PhaseTriangle> kind;
  std::vector<BranchPhases> branches;  // per branch triangle, by triangle index
  bool operator==(const StripePhase&) const = default;

  // F_ref where Eq. 5 is in the phase, else 0: what shading divides back out (pattern_frame.cpp).
  double eq5_reference() const { return frequency_scaled ? frequency_reference : 0; }
};

// The period to solve for when `wanted` (world units) is asked on `mesh` cut `subdivision`
// times (subdivided_mesh.h): no shorter than four mean edge lengths of the mesh solved on,
// below which the phase turns by more than π/2 per edge and the solve aliases. Raised, it is
// wanted·2^j (j ≥ 0; or the limit itself when that is within 10 % of wanted·2^j), so that
// patterns draw one whole level of it (frequency.h's "levels": "one") and never blend two.
// A 257² grid on [−1, 1]² (mean edge 0.0092) asked 0.01: 0.04; cut twice, 0.02.
double stripe_phase_period(const TriMesh2& mesh, double wanted, int subdivision = 1);
// The same for a mesh whose mean_edge_length is `mean_edge` (one pass over the mesh saved).
double stripe_phase_period(double mean_edge, double wanted, int subdivision);

// How finely to cut the field's triangles for a phase of period `wanted`: the smallest k that
// brings four mean edges within 10 % of the period (1 where the mesh is fine enough), no larger
// than keeps the phase mesh within `max_vertices` (then stripe_phase_period raises the period).
// The default scene's 513² field at 9 px: 1 at 1024 px, 2 at 1448 and 2048, 4 at 4096.
int stripe_phase_subdivision(const TriMesh2& mesh, double wanted, std::size_t max_vertices);
int stripe_phase_subdivision(const TriMesh2& mesh, double mean_edge, double wanted,
                             std::size_t max_vertices);

// Throws InternalError (core/check.h) for parameters out of their ranges above.
StripePhase solve_stripe_phase(const TensorField2& field, const StripePhaseParams& params);

struct PhaseSample {
  double phase = 0;  // radians; stripe centres at whole multiples of 2π
  Vec2 gradient;     // radians per world unit (of the linear part in a fork triangle)
};

// The phase at barycentric coordinates `bary` of field triangle `triangle` of `mesh` (the mesh
// it was solved on), with the corrections of the header in fork and branch triangles.
PhaseSample sample_phase(const StripePhase& phase, const TriMesh2& mesh, uint32_t triangle,
                         const std::array<double, 3>& bary);

// Where a point of a field triangle lies on a mesh solved on (its sub-triangle when the field's
// triangles are cut `subdivision`² times): found once per sample and shared by the phases cut
// alike (both of a render, as a rule), so the renderer locates a sample once, not per phase.
//
//   const SolvedLocation at = locate_solved(minor.subdivision, mesh, triangle, bary);
//   sample_phase(minor, at), sample_phase(major, at);  // = sample_phase(·, mesh, triangle, bary)
struct SolvedLocation {
  int subdivision = 1;
  std::size_t triangle = 0;      // on the mesh solved on
  std::array<Vec2, 3> corner{};  // its corners in the plane
  std::array<double, 3> bary{};  // the point's barycentric coordinates in it
};
SolvedLocation locate_solved(int subdivision, const TriMesh2& mesh, uint32_t triangle,
                             const std::array<double, 3>& bary);
// The same bits as sample_phase(phase, mesh, triangle, bary) for the location of that point;
// `at` is located for phase.subdivision (checked).
PhaseSample sample_phase(const StripePhase& phase, const SolvedLocation& at);

// The renderer's form (render/field_records.h): the point's sub-triangle and weights, no
// corners, and the phase's gradient from the gradients of the field triangle's weights of
// corners 1 and 2 — no division. sample_phase(phase, at, ∇w1, ∇w2) gives sample_phase(phase,
// mesh, triangle, bary)'s phase bit for bit and its gradient to rounding. (The gradients by
// reference: by value they went through the stack as 8-byte stores read back as a 16-byte load,
// half this call's time.)
struct SolvedPoint {
  int subdivision = 1;
  std::size_t triangle = 0;      // on the mesh solved on
  std::array<double, 3> bary{};  // in it
  bool up = true;                // an "up" sub-triangle (subdivided_mesh.h; all are for k = 1)
};
inline SolvedPoint locate_solved_point(int subdivision, uint32_t triangle,
                                       const std::array<double, 3>& bary) {
  SolvedPoint at;
  at.subdivision = subdivision;
  if (subdivision <= 1) {
    at.triangle = triangle, at.bary = bary;
    return at;
  }
  const SubTriangle sub = locate_sub_triangle(subdivision, bary);
  const auto k = static_cast<std::size_t>(subdivision);
  at.triangle = triangle * k * k + sub.local;
  at.bary = sub.bary;
  at.up = sub.local < k * (k + 1) / 2;  // subdivided_mesh.h's numbering: the "up" ones first
  return at;
}
PhaseSample sample_phase(const StripePhase& phase, const SolvedPoint& at, const Vec2& grad_w1,
                         const Vec2& grad_w2);

// θ(b) of a fork triangle: 0 at corner 0, 2π/3 at corner 1, 4π/3 at corner 2, linear along the
// sides and constant along rays from the centroid; it jumps by 2π on the segment from the
// centroid to corner 0.
double fork_angle(const std::array<double, 3>& bary);

}  // namespace tl
