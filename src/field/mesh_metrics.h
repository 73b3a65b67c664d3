// mesh_metrics.h — the mesh's resolution, which topology, refinement, resampling and glyph
// placement use to scale steps, radii and spacings.
//
//   const double h = mean_edge_length(field.mesh);   // a 257² grid on [-1, 1]²: ≈ 0.0092
#pragma once

#include "field/tensor_field.h"

namespace tl {

// Mean length of the triangles' edges (interior edges counted twice).
double mean_edge_length(const TriMesh2& mesh);

}  // namespace tl
