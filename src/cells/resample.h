// resample.h — even vertex spacing on cell boundaries (paper §5, "Preprocessing").
//
// Tensorlines come out of adaptive integration with irregular spacing. Each chain of the
// segmentation (a piece of boundary shared by at most two cells) is resampled once, so both
// neighbours get the very same vertices — no cracks:
//   1. the chain is cut into n pieces of equal arc length, n = round(L / d), d the middle of
//      [d_min, d_max] (at least one piece; the end points stay exactly where they are);
//   2. angle criterion: where the chord between two new points deviates by more than
//      `max_angle` from the line it replaces (from the eigenvector direction, for a tensorline;
//      from the original polyline, for the domain boundary), the original vertices in between
//      that deviate most are kept (inserted back, counted in `kept_by_angle`), recursively.
#pragma once

#include <functional>
#include <vector>

#include "field/vec.h"

namespace tl {

struct ResampleParams {
  double d_min = 0;  // 0: 0.5 × mean mesh edge length
  double d_max = 0;  // 0: 1.5 × mean mesh edge length
  double max_angle_degrees = 10;
};

struct ResampleResult {
  std::vector<Vec2> points;
  int kept_by_angle = 0;
};

// `direction_at(p)`, when given, returns the unit line direction the chain should follow at p
// (an eigenvector); without it the original polyline is the reference.
ResampleResult resample_polyline(const std::vector<Vec2>& line, double d_min, double d_max,
                                 double max_angle_degrees,
                                 const std::function<bool(Vec2, Vec2&)>& direction_at = {});

}  // namespace tl
