// phase_setup.h — Eq. 5's hand-off to the solver in one place: from the period a scene's layers
// ask for (in world units) and, when Eq. 5 goes into the solve, their eigenvalue mapping, to the
// solver's parameters and F_ref, the mapped eigenvalue at which the solved phase runs at ν.
//
// Eq. 5 multiplies η (a texture coordinate's change per pixel) by F(λ): a large F (expansion)
// means fewer periods per pixel, so the phase's target frequency at vertex i is ν·F_ref/F_i.
// F_ref is the smallest F of either eigenvalue over the field — one reference for both fields'
// phases, so that they share one base period and equal eigenvalues give equal spacings (a
// square mesh at isotropic points) — so the most compressed stripes have the period asked for
// (and the mesh carries them: the period is no shorter than stripe_phase_period allows), the
// others are wider by F/F_ref. The major field's stripes are scaled by λ2, the minor's by λ1
// (Eq. 5's η_t and η_s). Shading divides F_ref back out (shading/pattern_frame.cpp) so that a
// layer's Eq. 4 levels are those of the unscaled phase.
//
//   PhaseSetup s = phase_setup(field, EigenField::kMajor, 0.05, mapping);  // Eq. 5 in the solve
//   StripePhase phase = solve_stripe_phase(field, s.params);
//   phase.frequency_reference = s.frequency_reference;
#pragma once

#include <cmath>
#include <optional>

#include "field/invariants.h"
#include "field/tensor_field.h"
#include "phase/stripe_phase.h"

namespace tl {

struct PhaseSetup {
  StripePhaseParams params;
  double frequency_reference = 1;  // F_ref (1 without Eq. 5 in the solve)
  // What was asked, for a render to say when the budget raised the period (params.period is
  // then about period_asked · 2^j, j ≥ 1, and every fork ends 2^j stripes at once): the period,
  // and the vertices of the mesh cut as finely as it needs, budget aside. (Within the budget
  // the period solved may still be up to 10 % longer: stripe_phase_period.)
  double period_asked = 0;
  std::size_t vertices_asked = 0;
  bool raised() const { return params.period > 1.5 * period_asked; }
  int stripes_per_fork() const {  // 2^j
    return raised()
               ? static_cast<int>(std::exp2(std::round(std::log2(params.period / period_asked))))
               : 1;
  }
};

// A phase mesh's memory while it is solved: at most 0.7 kB a vertex (measured 0.6 kB since the
// edge terms are dropped before the solve: Fig. 4a at 2048 px, 1.6 M vertices, a 1.0 GB peak; at
// 8192 px 18.9 M, 10.7 GB), and 50 B a vertex in the cache. Kept at 0.7 so that the default
// budget, and the periods it raises, stay those of the references.
constexpr double kPhaseBytesPerVertex = 700;
// The most vertices a phase is solved on by default (the field's triangles cut finer for short
// periods, subdivided_mesh.h): 2.8 GB solving, a 200 MB cache file; beyond it the period is
// raised by whole octaves (stripe_phase_period). A scene raises it with film.phase_memory_mb.
constexpr std::size_t kPhaseVertexBudget = 4'000'000;
// The budget in vertices for `memory_mb` megabytes per phase solve (2800 MB: the default).
std::size_t phase_vertex_budget(double memory_mb);

// `period`: the finest stripe period asked, in world units (the field's triangles cut so that
// the phase mesh carries it, within `max_vertices`; else raised, stripe_phase_period);
// `eq5`: the layers' common mapping when Eq. 5 goes into the solve, none for an even phase.
PhaseSetup phase_setup(const TensorField2& field, EigenField which, double period,
                       const std::optional<EigenvalueMapping>& eq5,
                       std::size_t max_vertices = kPhaseVertexBudget);

}  // namespace tl
