// ellipsoid_lanes.h — the exact ray–ellipsoid test of ellipsoid.h over up to 16 rays at once
// (one Embree packet's rays that reach a glyph's bounds), as vector code (shading/lanes.h).
//
//   EllipsoidRays rays;  rays.count = n;  rays.ox[i] = …;   // n ≤ 16 rays, structure of arrays
//   EllipsoidRayHits hits;
//   intersect(frame_of(glyph), rays, hits);                 // hits.hit[i], hits.t[i], hits.n*[i]
//
// Per ray the same operations in the same order as intersect(EllipsoidFrame, …) of ellipsoid.h,
// its branches as selections, so every lane gives that function's bits (tested): the reference
// tracer (one ray at a time) and the packets agree. Superquadric glyphs are not handled here.
#pragma once

#include <array>

#include "glyphs/ellipsoid.h"
#include "shading/shading_batch.h"

namespace tl {

struct EllipsoidRays {
  int count = 0;  // rays 0 … count − 1; intersect() repeats ray 0 into the others
  LaneDoubles ox{}, oy{}, oz{}, dx{}, dy{}, dz{}, t_min{}, t_max{};
};

struct EllipsoidRayHits {
  std::array<bool, kBatchLanes> hit{};  // a hit with t in (t_min, t_max)
  LaneDoubles t{}, nx{}, ny{}, nz{};    // its ray parameter and unit outward normal
};

void intersect(const EllipsoidFrame& frame, EllipsoidRays& rays, EllipsoidRayHits& hits);

}  // namespace tl
