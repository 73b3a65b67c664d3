// grid_mesh.h — the triangles of an nx × ny grid of vertices numbered row by row (vertex
// j·nx + i at column i, row j): two counter-clockwise triangles per grid square, split along
// alternating diagonals (square (i, j) along / where i + j is even, along \ where it is odd, a
// "union jack"). A grid split along one diagonal everywhere is not mirror-symmetric, and the
// linear interpolation on it carries the split into the topology: on the two-point load's
// 257² grid, separatrices crossing the domain ended three mesh steps from their mirror images.
// With an even number of squares a side (the built-in fields' 2^k + 1 vertices) this split has
// the square's mirrors, x → −x, y → −y and x ↔ y (tests/segmentation/
// test_segmentation_mirror.cpp). Shared by the built-in generators (plane_cut.h, cantilever.h).
#pragma once

#include "field/tensor_field.h"

namespace tl {

inline void add_grid_triangles(TriMesh2& mesh, int nx, int ny) {
  mesh.triangles.reserve(mesh.triangles.size() + static_cast<std::size_t>(nx - 1) * (ny - 1) * 2);
  for (int j = 0; j + 1 < ny; ++j)
    for (int i = 0; i + 1 < nx; ++i) {
      const uint32_t a = static_cast<uint32_t>(j * nx + i), b = a + 1;
      const uint32_t c = a + static_cast<uint32_t>(nx), d = c + 1;
      if ((i + j) % 2 == 0) {
        mesh.triangles.push_back({a, b, d});
        mesh.triangles.push_back({a, d, c});
      } else {
        mesh.triangles.push_back({a, b, c});
        mesh.triangles.push_back({b, d, c});
      }
    }
}

}  // namespace tl
