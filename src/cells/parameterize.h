// parameterize.h — texture coordinates (s, t) ∈ [0, 1]² for a quadrangular cell.
//
// Convention (the renderer and the patterns rely on it): the cell's boundary, counter-
// clockwise, is four sides; the two sides along the major field are t = 0 (bottom, s from 0
// to 1) and t = 1 (top, s from 1 to 0); the two along the minor field are s = 1 (right, t
// from 0 to 1) and s = 0 (left, t from 1 to 0). So t is constant along major tensorlines and
// s along minor ones: stripes of t follow the major field. Each side is mapped by arc length.
//
// Interior vertices: Floater's mean value weights w_ij = (tan(α/2) + tan(β/2)) / |x_i − x_j|
// (α, β the angles at x_i beside edge ij). They are always positive, so with the boundary on
// the convex unit square the map is a Tutte embedding: bijective, no flipped triangle
// (Floater 2003). One sparse LU factorization, two solves.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "field/vec.h"

namespace tl {

struct QuadMapInput {
  const std::vector<Vec2>* points;  // boundary first, then interior
  const std::vector<std::array<uint32_t, 3>>* triangles;
  std::size_t boundary_points = 0;       // the outer loop, counter-clockwise
  std::array<std::size_t, 4> corners{};  // boundary indices: bottom-left,
                                         // bottom-right, top-right, top-left
};

// (s, t) per point; empty when the input cannot be mapped (corners out of order, a singular
// system). `flipped` counts triangles with negative area in (s, t).
std::vector<Vec2> map_quad_to_unit_square(const QuadMapInput& in, int* flipped = nullptr);

}  // namespace tl
