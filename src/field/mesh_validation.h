// mesh_validation.h — checks a field before any stage uses it, and makes the few repairs
// that are safe.
//
// Errors (InputError naming `file`, the element and the fix):
//   - a triangle index out of range,
//   - a non-finite point coordinate or tensor component,
//   - a zero-area triangle (area ≤ 1e-14 × bounding-box area) that the repairs below left,
//   - a non-manifold edge (shared by more than two triangles),
//   - a folded (inverted) triangle: two triangles that share an edge and lie on the same side
//     of it, i.e. overlap,
//   - a mesh with no triangles.
// Repairs (counted in the report):
//   - coincident points welded, triangles that use a point twice dropped, collinear slivers
//     removed with their long side's neighbour split (mesh_repair.h), before the checks,
//   - clockwise triangles are turned counter-clockwise (input winding carries no meaning for
//     a planar domain; only consistency does, and that is checked after the repair),
//   - vertices no triangle uses are removed (cutting filters often leave them).
#pragma once

#include <cstddef>
#include <string>

#include "field/mesh_repair.h"
#include "field/tensor_field.h"

namespace tl {

struct ValidationReport {
  MeshRepairs repairs;
  std::size_t reoriented_triangles = 0;
  std::size_t removed_vertices = 0;
};

ValidationReport validate_and_repair(TensorField2& field, const std::string& file);

}  // namespace tl
