// knit_layer.h — a stockinette knit (paper Fig. 7c): columns of V-shaped stitches whose wales
// follow the major field, so from afar it reads as major lines, and whose slanted legs show
// the directions of maximal shear up close.
//
//   parameter    JSON key       default           meaning
//   period_px    "period_px"    12                stitch width on screen, pixels (Eq. 3–4)
//   period_mm    "period_mm"    —                 on paper, in mm at the film's dpi (posters)
//   period_domain "period_domain" —                 a fraction of the domain's width (any size)
//                                                 instead of period_px
//   leg_angle    "leg_angle"    45                slant of each leg from the wale, degrees: 45
//                                                 puts the legs along the directions of maximal
//                                                 shear (the lattice is square on screen over
//                                                 global phases, pattern_frame.h)
//   coordinates  "coordinates"  "global"          global: the fields' global phases (wales along
//                                                 the major phase) | cell: the cell's (s, t)
//                                                 (pattern_frame.h)
//   frequency    "frequency"    "even"            even (Eq. 3) | eigenvalue (Eq. 5)
//   mapping      "mapping"      {a:1, sigma:0.8}  F of Eq. 2 for frequency "eigenvalue"
//   levels       "levels"       "auto"            one level or Eq. 4's blend of two: "one",
//                                                 "blend", "auto" (one over global phases;
//                                                 frequency.h)
//   color        "color"        [0.6,0.45,0.3]    the yarn, or {"scalar", "map", "range"}
//                                                  (pattern_color.h)
//   background   "background"   [0.03,0.03,0.03,1]  between the stitches
//
// Geometry: along a wale (the s axis, which the major field follows) stitches repeat every
// unit of s·ns; across (t·nt) wales sit side by side. A stitch is two elliptical legs leaning
// ±leg_angle that reach into the stitch above, so each point takes the higher of its own
// stitch and the one below. The yarn is shaded by its height with fine fibre striations. Over
// global phases wales are centred on whole periods; the V's point turns round where the phase
// along the wale flips sign (the cut from a degenerate point).
#pragma once

#include "shading/color.h"
#include "shading/frequency.h"
#include "shading/layer_params.h"
#include "shading/pattern_color.h"
#include "shading/pattern_frame.h"

namespace tl {

struct KnitLayer {
  static constexpr const char* kType = "knit";
  double leg_angle_degrees = 45;
  PatternScale scale{12, FrequencyMode::kEven, {}};  // period_px, frequency, mapping (frequency.h)
  PatternCoordinates coordinates = PatternCoordinates::kGlobal;  // pattern_frame.h
  PatternColor color{{0.6, 0.45, 0.3}};
  Rgba background{0.03, 0.03, 0.03, 1};  // premultiplied
};

// Yarn height in [0, 1] (0: a gap) at knit coordinates (along, across) = (s·ns, t·nt).
double knit_height(const KnitLayer& layer, double along, double across);
Rgba shade(const KnitLayer& layer, const ShadingPoint& p);
// Reads the keys of the table above (\"type\" and the common keys are layer.h's).
void read_params(JsonReader& r, KnitLayer& layer, const LayerReadContext& context);

}  // namespace tl
