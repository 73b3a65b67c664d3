// trajectory_layer.h — principal stress trajectories as line art (issue 38): evenly spaced
// tensorlines of the major and / or minor field (segmentation/trajectories.h), drawn as
// anti-aliased lines in the render and as vector paths in PDF and SVG figures (one group per
// field, pipeline/figure_outputs.cpp), both from the same runs below.
//
//   parameter          JSON key              default           meaning
//   direction          "direction"           "both"            major | minor | both
//   separation         "separation"          0.04              line spacing d_sep, a fraction
//                                                              of the domain width
//   separation_mm      "separation_mm"       (unset)           d_sep on paper at the film's
//                                                              dpi, in place of separation
//   test_ratio         "test_ratio"          0.5               a line ends nearer than this ·
//                                                              d_sep to another of its field
//   line_width_px      "line_width_px"       1.5               line width, pixels
//   major_color        "major_color"         [0.1,0.1,0.1]     major trajectories
//   minor_color        "minor_color"         [0.1,0.1,0.1]     minor trajectories
//   color_by           "color_by"            "field"           field: the two colours above;
//                                                              sign: by the sign of the line's
//                                                              own principal stress
//   color              "color"               (unset)           {scalar, map, range}: the lines
//                                                              coloured by a scalar
//                                                              (pattern_color.h; 64 levels
//                                                              along a line) in place of the
//                                                              field or sign colours; or one
//                                                              RGB for both fields
//   tension_color      "tension_color"       [0.75,0.08,0.05]  color_by sign: σ > 0
//   compression_color  "compression_color"   [0.05,0.2,0.7]    color_by sign: σ < 0
//   width_by           "width_by"            "none"            none | stress: width × the line's
//                                                              own |σ| / λ_ref, clamped to
//                                                              [0.25, 2] in steps of 0.25
//   dashed_compression "dashed_compression"  false             compression drawn dashed
//   dash_px            "dash_px"             6                 dash and gap length, pixels
//
// A line's own principal stress is λ1 along a major trajectory and λ2 along a minor one,
// probed at every segment's midpoint. A line is cut into runs where its colour, width or
// dashing changes; a run is one vector path, its dashes start at the run's first point. Widths
// and dashes are in pixels at the hit, as the topology overlay's. Transparent off the lines.
#pragma once

#include <memory>
#include <vector>

#include "field/tensor_field.h"
#include "segmentation/segmentation.h"
#include "shading/color.h"
#include "shading/layer_params.h"
#include "shading/line_art.h"
#include "shading/pattern_color.h"
#include "shading/shading_point.h"

namespace tl {

struct TrajectoryLayer {
  static constexpr const char* kType = "trajectories";
  std::vector<EigenField> fields = {EigenField::kMajor, EigenField::kMinor};
  double separation = 0.04;
  double separation_mm = 0;  // > 0: replaces separation (set_film_scale-like, at prepare)
  double dpi = 300;          // the film's, for separation_mm
  double test_ratio = 0.5;
  double line_width_px = 1.5;
  Rgb major_color{0.1, 0.1, 0.1}, minor_color{0.1, 0.1, 0.1};
  bool color_by_sign = false;
  PatternColor color;  // by_scalar given: the lines' colour (its range resolved with the others)
  Rgb tension_color{0.75, 0.08, 0.05}, compression_color{0.05, 0.2, 0.7};
  bool width_by_stress = false;
  bool dashed_compression = false;
  double dash_px = 6;
};

// The trajectories as line art (line_art.h): one run per piece of a trajectory drawn alike (its
// colour, width and dashing), ArtRun::line the trajectory's index, ArtRun::group its field and
// sign (trajectory_group).
struct TrajectoryGeometry {
  double separation = 0;  // d_sep used, in the field's length unit
  LineArt art;
};
int trajectory_group(EigenField field, bool compression);
EigenField group_field(int group);
bool group_compression(int group);

// Traces the trajectories of `field` (as segmented) for `layer`; `domain_px`: the domain's
// width in film pixels (for separation_mm); `locator`: the field's (the render's). Computed
// state of the prepared scene.
std::shared_ptr<const TrajectoryGeometry> prepare_trajectories(const TrajectoryLayer& layer,
                                                               const TensorField2& field,
                                                               const PointLocator& locator,
                                                               const Segmentation& seg,
                                                               double domain_px);

Rgba shade(const TrajectoryLayer& layer, const TrajectoryGeometry* lines, const ShadingPoint& p);

void read_params(JsonReader& r, TrajectoryLayer& layer, const LayerReadContext& context);

}  // namespace tl
