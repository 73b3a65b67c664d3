#include "phase/phase_setup.h"

#include <algorithm>
#include <cmath>

#include "field/eigen2.h"
#include "phase/subdivided_mesh.h"

namespace tl {

std::size_t phase_vertex_budget(double memory_mb) {
  return static_cast<std::size_t>(
      std::max(1.0, std::floor(memory_mb * 1e6 / kPhaseBytesPerVertex)));
}

PhaseSetup phase_setup(const TensorField2& field, EigenField which, double period,
                       const std::optional<EigenvalueMapping>& eq5, std::size_t max_vertices) {
  PhaseSetup setup;
  setup.params.field = which;
  setup.params.subdivision = stripe_phase_subdivision(field.mesh, period, max_vertices);
  setup.params.period = stripe_phase_period(field.mesh, period, setup.params.subdivision);
  setup.period_asked = period;
  setup.vertices_asked =
      subdivided_vertex_count(field.mesh, stripe_phase_subdivision(field.mesh, period, SIZE_MAX));
  if (!eq5) return setup;
  std::vector<double>& scale = setup.params.frequency_scale;
  scale.resize(field.tensors.size());
  double reference = INFINITY;
  for (std::size_t v = 0; v < field.tensors.size(); ++v) {
    const Eigen2 e = eigen_decompose(field.tensors[v]);
    scale[v] = (*eq5)(which == EigenField::kMajor ? e.lambda2 : e.lambda1);
    // The smallest F of either eigenvalue, the same for both fields' phases: one base period,
    // so that equal eigenvalues give equal spacings (Eq. 5 between the two stripe sets).
    reference = std::min({reference, (*eq5)(e.lambda1), (*eq5)(e.lambda2)});
  }
  for (double& f : scale) f = reference / f;
  setup.frequency_reference = reference;
  return setup;
}

}  // namespace tl
