// triangulate.h — constrained Delaunay triangulation of one cell (CGAL), non-convex shapes
// and holes kept.
//
// The loops' points and segments are inserted as constraints; interior Steiner points are
// added on a global grid of the given spacing (aligned to the origin, so the result does not
// depend on the cell's position in a list), at least half a spacing from the boundary.
// Steiner points are only ever placed inside: CGAL's Delaunay mesher would also split
// constrained boundary edges, and a point added on a shared edge of one cell but not its
// neighbour is a crack. Faces are kept when they lie inside an odd number of loops.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "field/vec.h"

namespace tl {

struct CellTriangulation {
  std::vector<Vec2> points;  // the loops' points first, in order, then Steiner points
  std::vector<std::array<uint32_t, 3>> triangles;  // counter-clockwise
  std::size_t boundary_points = 0;                 // how many of `points` are loop points
  std::vector<uint32_t> loop_index;  // per loop point (all loops, in order): its index in `points`
                                     // (a point a loop visits twice is stored once)
};

// `loops[0]` is the outer boundary (counter-clockwise), the others holes; each loop is closed
// implicitly (its last point connects to its first). `spacing` ≤ 0: no Steiner points.
// `extra` points are inserted as well (inside the loops, away from them).
CellTriangulation triangulate_cell(const std::vector<std::vector<Vec2>>& loops, double spacing,
                                   const std::vector<Vec2>& extra = {});

}  // namespace tl
