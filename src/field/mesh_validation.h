// mesh_validation.h — checks a field before any stage uses it, and makes the few repairs
// that are safe.
//
// Errors (InputError naming `file`, the element and the fix):
//   - a triangle index out of range, or a triangle that uses one vertex twice,
//   - a non-finite point coordinate or tensor component,
//   - a zero-area triangle (area ≤ 1e-14 × bounding-box area),
//   - a non-manifold edge (shared by more than two triangles),
//   - a folded (inverted) triangle: two triangles that share an edge and lie on the same side
//     of it, i.e. overlap,
//   - a mesh with no triangles.
// Repairs (counted in the report):
//   - clockwise triangles are turned counter-clockwise (input winding carries no meaning for
//     a planar domain; only consistency does, and that is checked after the repair),
//   - vertices no triangle uses are removed (cutting filters often leave them).
#pragma once

#include <cstddef>
#include <string>

#include "field/tensor_field.h"

namespace tl {

struct ValidationReport {
  std::size_t reoriented_triangles = 0;
  std::size_t removed_vertices = 0;
};

ValidationReport validate_and_repair(TensorField2& field, const std::string& file);

}  // namespace tl
