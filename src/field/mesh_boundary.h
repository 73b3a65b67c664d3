// mesh_boundary.h — the closed boundary loops of a triangle mesh.
//
// A boundary edge belongs to one triangle only. Chained head to tail they form closed loops,
// counter-clockwise around the domain (the triangles are CCW) and clockwise around holes.
// Loops are returned in a fixed order (by their lowest vertex index) so results never depend
// on hashing. A pinched vertex (two loops touching) is split between them by taking, at each
// step, the outgoing edge that turns most to the right.
#pragma once

#include <cstdint>
#include <vector>

#include "field/tensor_field.h"

namespace tl {

struct BoundaryLoop {
  std::vector<uint32_t> vertices;  // closed: the last vertex connects back to the first
  bool outer = true;               // counter-clockwise (positive area)
};

std::vector<BoundaryLoop> boundary_loops(const TriMesh2& mesh);

}  // namespace tl
