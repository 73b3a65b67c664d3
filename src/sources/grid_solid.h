// grid_solid.h — the tetrahedra of an n × n × n grid of cubes whose (n + 1)³ vertices are
// numbered layer by layer (vertex (k·(n + 1) + j)·(n + 1) + i at column i, row j, layer k): six
// per cube, the paths from its lowest to its highest corner along the axes in every order
// (Freudenthal's, or Kuhn's, triangulation), so that neighbouring cubes split their shared face
// along the same diagonal and the solid conforms. For solids built from closed forms: the
// solid-cut tests and tools/bench/cut_bench.
#pragma once

#include <array>

#include "sources/vtk_dataset.h"

namespace tl {

inline void add_grid_tetrahedra(VtkDataset& ds, int n) {
  const auto id = [n](const std::array<int, 3>& c) {
    return static_cast<uint32_t>((c[2] * (n + 1) + c[1]) * (n + 1) + c[0]);
  };
  const int order[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        for (const auto& o : order) {
          std::array<int, 3> c{i, j, k};
          VtkDataset::SolidCell cell;
          cell.v[0] = id(c);
          for (std::size_t s = 0; s < 3; ++s) {
            ++c[static_cast<std::size_t>(o[s])];
            cell.v[s + 1] = id(c);
          }
          cell.cell = static_cast<uint32_t>(ds.solids.size());
          cell.type = 10;
          ds.solids.push_back(cell);
        }
  ds.cells = ds.solids.size();
}

}  // namespace tl
