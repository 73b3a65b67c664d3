// trajectories.h — principal stress trajectories of a segmented field: evenly spaced tensorlines
// of the major and / or minor field (topology/even_tensorlines.h), traced on the field in its
// own scale with the segmentation's tracer and degenerate points, so they stop at the capture
// radius as its separatrices do and do not depend on the unit the solver wrote.
//
//   parameter    meaning
//   fields       which fields: major, minor or both
//   separation   d_sep as a fraction of the domain width (the longer side of its bounding box)
//   test_ratio   d_test / d_sep: a line ends nearer than this to another of its field
//
//   TrajectoryParams p;  p.separation = 0.03;
//   const Trajectories t = trace_trajectories(field, segment_field(field), p);
//   t.lines[0]  // major trajectories (when asked for), then minor
#pragma once

#include <string>
#include <vector>

#include "segmentation/segmentation.h"
#include "topology/even_tensorlines.h"

namespace tl {

struct TrajectoryParams {
  std::vector<EigenField> fields = {EigenField::kMajor, EigenField::kMinor};
  double separation = 0.04;  // of the domain width
  double test_ratio = 0.5;
};

struct Trajectories {
  double separation = 0;          // d_sep in the field's length unit
  std::vector<Tensorline> lines;  // in `fields` order, each field's lines in seeding order
};

// "major", "minor" or "both" (major first) as the fields to trace; false for another word.
bool parse_trajectory_fields(const std::string& text, std::vector<EigenField>& out);

// `locator`, when given, is one already built for the field's mesh (the render's).
Trajectories trace_trajectories(const TensorField2& field, const Segmentation& seg,
                                const TrajectoryParams& params,
                                const PointLocator* locator = nullptr);

// The lines as a .vtp ParaView opens (PolyData: one poly-line a line, cell data `field`
// 0 major / 1 minor and `id`) or a .csv of their points (line, field, point, x, y), by the file's
// ending; written atomically. Throws InputError for another ending.
void write_trajectories(const Trajectories& t, const std::string& path);
// The check write_trajectories makes, for a command to refuse the name before the work.
void check_trajectory_file_name(const std::string& path);

}  // namespace tl
