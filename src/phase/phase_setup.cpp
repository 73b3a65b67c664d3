#include "phase/phase_setup.h"

#include <algorithm>
#include <cmath>

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include "field/eigen2.h"
#include "field/mesh_metrics.h"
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
  const double h = mean_edge_length(field.mesh);  // once: a pass over every triangle's sides
  const int asked = stripe_phase_subdivision(field.mesh, h, period, SIZE_MAX);
  setup.params.subdivision =
      asked == 1 ? 1 : stripe_phase_subdivision(field.mesh, h, period, max_vertices);
  setup.params.period = stripe_phase_period(h, period, setup.params.subdivision);
  setup.period_asked = period;
  setup.vertices_asked = subdivided_vertex_count(field.mesh, asked);
  if (!eq5) return setup;
  std::vector<double>& scale = setup.params.frequency_scale;
  scale.resize(field.tensors.size());
  // Per vertex alone, in parallel; the smallest F is the same in any order.
  const double reference = tbb::parallel_reduce(
      tbb::blocked_range<std::size_t>(0, field.tensors.size(), 4096), double(INFINITY),
      [&](const tbb::blocked_range<std::size_t>& range, double least) {
        for (std::size_t v = range.begin(); v != range.end(); ++v) {
          const Eigen2 e = eigen_decompose(field.tensors[v]);
          scale[v] = (*eq5)(which == EigenField::kMajor ? e.lambda2 : e.lambda1);
          // The smallest F of either eigenvalue, the same for both fields' phases: one base
          // period, so that equal eigenvalues give equal spacings (Eq. 5 between the two sets).
          least = std::min({least, (*eq5)(e.lambda1), (*eq5)(e.lambda2)});
        }
        return least;
      },
      [](double a, double b) { return std::min(a, b); });
  for (double& f : scale) f = reference / f;
  setup.frequency_reference = reference;
  return setup;
}

}  // namespace tl
