// vtk_cells.h — the planar cells FEM meshes use, as linear triangles.
//
//   | VTK type                 | id | split into                                             |
//   |--------------------------|----|--------------------------------------------------------|
//   | triangle                 |  5 | itself                                                 |
//   | triangle strip           |  6 | each three consecutive points                          |
//   | polygon (convex)         |  7 | a fan from its first vertex                            |
//   | pixel                    |  8 | a quad (0, 1, 3, 2), then as a quad                    |
//   | quad                     |  9 | two triangles along the shorter diagonal               |
//   | quadratic triangle       | 22 | four, through its edge midpoints (nodes 3, 4, 5)       |
//   | quadratic quad           | 23 | four corner triangles and the inner quad of midpoints  |
//   | biquadratic quad         | 28 | eight around its centre node (8)                       |
//   | Lagrange triangle        | 69 | orders 1–3 (3, 6, 10 nodes): the n² triangles of its   |
//   |                          |    | node lattice, VTK's node order (dolfinx writes 69 even |
//   |                          |    | for linear triangles)                                  |
//   | Lagrange quadrilateral   | 70 | orders 1–3 (4, 9, 16 nodes): the n² squares of its     |
//   |                          |    | lattice, each split as a quad                          |
//   | tetrahedron, voxel,      |10– | kept whole for a plane cut (solid_cut.h), by their     |
//   | hexahedron, wedge,       | 14 | corners; so are their quadratic (24–27, 29) and        |
//   | pyramid                  |    | Lagrange (71–74) forms                                 |
//   | vertex, poly-vertex,     |1–4 | skipped: boundary elements many codes write beside the |
//   | line, poly-line          |    | faces; counted, and `info` says how many               |
//
// Bézier cells (75, 76) are not read: their inner nodes are control points, not values.
// Quadratic cells are evaluated at their nodes only: the field is linear on each sub-triangle,
// which is what the rest of tensorloom works with. A non-convex polygon or any other type is an
// error naming the cell and the type. Worked example: the quad (0,0) (2,0) (2,1) (0,1) has
// diagonals of equal length; ties take 0–2, giving (0, 1, 2) and (0, 2, 3).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "field/vec.h"
#include "sources/vtk_dataset.h"

namespace tl {

enum class CellSplit { kTriangles, kSkipped, kSolid };

// Appends the triangles of one cell (point ids as given) to `out`. Throws InputError (naming
// `file` and `where`) for a cell tensorloom cannot read, or a node count that does not fit
// the type.
CellSplit split_vtk_cell(int type, const std::vector<uint32_t>& ids,
                         const std::vector<Vec3>& points, const std::string& file,
                         const std::string& where, std::vector<std::array<uint32_t, 3>>& out);

// A reader's cell, into `ds`: its triangles (split_vtk_cell), or a solid cell kept for a cut
// (solid_cut.h), each numbered `cell`; skipped cells counted.
void add_vtk_cell(int type, const std::vector<uint32_t>& ids, std::size_t cell,
                  const std::string& file, const std::string& where, VtkDataset& ds);

}  // namespace tl
