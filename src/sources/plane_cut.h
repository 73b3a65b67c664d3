// plane_cut.h — a planar cut through the loaded cube, sampled on a triangulated grid.
//
// A general cut is a rectangle in space: a corner `origin` and two orthogonal edge vectors
// `u`, `v`; its 2D coordinates are lengths along them, so the domain is [0, |u|] × [0, |v|].
// The axis-aligned shortcuts instead keep world units centred on the cube's axis, so that 2D
// coordinates read like the world ones:
//   z=c   the horizontal cut at height c:  2D (x, y),  domain [−h, h]²
//   y=c   a vertical cut:                   2D (x, z)
//   x=c   a vertical cut:                   2D (y, z)
// The 2D tensor is the in-plane part Eᵀ·σ·E of the 3D stress, E = [e1 e2] (3×2).
//
// Sampling: N × M vertices on a regular grid, each grid square split into two triangles along
// the same diagonal. The rectangle must lie inside the cube.
#pragma once

#include <string>

#include "field/tensor_field.h"
#include "sources/cube_load.h"

namespace tl {

struct PlaneCut {
  PlaneFrame frame;         // 2D → 3D; e1, e2 orthonormal
  Vec2 lower{-1, -1};       // domain corner in 2D coordinates
  Vec2 upper{1, 1};         // opposite corner
  std::string description;  // "z=0.5" or "origin (..), u (..), v (..)"
};

// Parses "x=c", "y=c" or "z=c" for a cube of half size h. Throws InputError naming the text.
PlaneCut parse_axis_plane(const std::string& text, double half_size);

// A general rectangle; throws InputError when u or v is zero or they are not orthogonal.
PlaneCut make_plane_cut(Vec3 origin, Vec3 u, Vec3 v);

// The in-plane part of a 3D stress in the frame (e1, e2).
SymTensor2 in_plane_part(const Stress3& s, const PlaneFrame& frame);

// Samples the load case on the cut with nx × ny vertices (each ≥ 2). Throws InputError when
// the cut leaves the cube or the resolution is impossible. The field's metadata records the
// generator's parameters (loads, ν, half size, min depth, the plane).
TensorField2 sample_plane_cut(const CubeLoadCase& loads, const PlaneCut& cut, int nx, int ny);

}  // namespace tl
