#include "field/mesh_metrics.h"

namespace tl {

double mean_edge_length(const TriMesh2& mesh) {
  double sum = 0;
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) sum += length(mesh.points[t[(k + 1) % 3]] - mesh.points[t[k]]);
  return mesh.triangles.empty() ? 0.0 : sum / (3.0 * static_cast<double>(mesh.triangles.size()));
}

}  // namespace tl
