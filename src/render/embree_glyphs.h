// embree_glyphs.h — ellipsoid glyphs as one Embree user geometry, one primitive per glyph
// (Embree's analytic-sphere tutorial pattern, not N instances): bounds from the rotated radii,
// intersect and occluded callbacks that run the exact test of glyphs/ellipsoid.h for every
// valid ray of whatever packet size Embree hands them.
#pragma once

#include <embree3/rtcore.h>

#include <vector>

#include "glyphs/ellipsoid.h"

namespace tl {

// Creates the geometry on `device`, attaches it to `scene` with `geometry_id` and ray mask
// `mask`; `frames` (one per glyph, frame_of(glyph)) and their glyphs must outlive the scene.
void attach_glyphs(RTCDevice device, RTCScene scene, const std::vector<EllipsoidFrame>& frames,
                   unsigned geometry_id, unsigned mask);

}  // namespace tl
