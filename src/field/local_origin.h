// local_origin.h — where the render puts a field's origin so that single precision suffices.
//
// Embree's vertices and the camera's rays are single precision: a domain of size 1 placed at
// 10⁶ (a georeferenced or UTM-placed mesh) has only about 0.06 between neighbouring floats and
// renders blocky; at 10⁸ nothing is hit. The render therefore moves the field by −c before
// anything sees it: c = 0 for a domain whose centre is within 16 extents of the origin (a float
// resolves a millionth of it there: the built-in fields, a cantilever on [0, 10], a part at
// [100, 140] mm — those render exactly as before), else the domain's centre rounded to a
// multiple of a power of two no smaller than its extent: a round number, so that x − c is
// exact for coordinates on that grid. The files still speak of
// the field's own coordinates: the EXR's worldToNDC and worldToCamera put c back.
//
//   const Vec2 c = local_origin(field.mesh);       // (1e6, 0) for [1e6 − 1, 1e6 + 1] × [−1, 1]
//   translate_points(field.mesh, -c);
#pragma once

#include <array>

#include "field/tensor_field.h"

namespace tl {

Vec2 local_origin(const TriMesh2& mesh);

void translate_points(TriMesh2& mesh, Vec2 by);

// A row-major matrix for column vectors acting on local coordinates (p − c), made to act on
// the field's own: M · T(−c).
std::array<double, 16> from_field_coordinates(const std::array<double, 16>& local, Vec2 c);

}  // namespace tl
