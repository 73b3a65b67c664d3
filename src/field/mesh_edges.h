// mesh_edges.h — a triangle mesh's edges, each once: what the refinement's region grouping and
// the phase mesh's cut number their work by.
//
//   const auto edges = mesh_edges(field.mesh);   // {a, b} with a < b, sorted
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "field/tensor_field.h"

namespace tl {

// The unique edges of a triangle mesh (lower index first, sorted). Bucketed by the lower vertex
// (a counting sort) and each bucket's few higher vertices sorted: the order of one sort of all
// sides, in linear time (a 513² field has 786 000 edges, asked for by every segmentation and
// every cut phase).
std::vector<std::array<uint32_t, 2>> mesh_edges(const TriMesh2& mesh);

}  // namespace tl
