// mesh_repair.h — the repairs real writers' meshes need before tensorloom can use them, each
// counted so that `info` can say what was changed (nothing is changed silently).
//
// 1. Coincident points are welded. A cutter (vtkCutter, ParaView's Slice) and DG writers give
//    every triangle its own three points; points closer than 1e-6 of the mean edge length are
//    one node (the lowest index kept; the others' triangles use it). Where the welded points'
//    tensors differ (a discontinuous field) the first one's value is kept, and the largest
//    difference is reported.
// 2. Degenerate triangles are removed, keeping the mesh conforming:
//    - a triangle that uses one point twice (after welding: one with a zero-length side) is
//      dropped: its two other sides pair with each other's neighbours;
//    - a collinear sliver (its height below 1e-7 of the mean edge length: a cut plane through
//      a mesh vertex makes them) is dropped, and the triangle across its long side is split at
//      the sliver's middle vertex, so that the two short sides find their neighbour. Area and
//      vertex values are unchanged: the middle vertex lies on the long side.
//    Worked example: the square (0,0) (1,0) (1,1) (0,1) = points 0 1 2 3 and m = 4 = (0.5, 0.5)
//    on its diagonal, as (0,1,4) (1,2,4) (0,4,2) (0,2,3): (0,4,2) is a sliver with long side
//    0–2; it goes, and (0,2,3) across that side becomes (0,4,3) (4,2,3) — four triangles,
//    area 1, every inner side shared by two.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "field/tensor_field.h"

namespace tl {

struct MeshRepairs {
  std::size_t welded_points = 0;
  double welded_tensor_difference = 0;  // largest |ΔT| of welded points, over max |T|
  std::size_t dropped_degenerate = 0;   // triangles that used one point twice
  std::size_t removed_slivers = 0;
  std::size_t split_triangles = 0;  // neighbours split at a sliver's middle vertex
};

// Indices must be in range (mesh_validation.h checks them first).
MeshRepairs repair_mesh(TensorField2& field);

// Step 1 alone: for each point, the point it is welded to (itself when it is kept). Cell data
// is fitted at the points on the welded mesh (vtk_dataset.cpp), before validation welds it.
std::vector<uint32_t> coincident_points(const TriMesh2& mesh);

}  // namespace tl
