// shear_layer.h — lines along the directions of maximal shear (paper Fig. 7b): the bisectors
// of the two eigenvector directions, i.e. the diagonals of the cell's (s, t) lattice measured
// in pixels.
//
//   parameter   JSON key      default        meaning
//   period_px   "period_px"   8              lattice period on screen, pixels (Eq. 3–4); the
//                                            diagonal lines are period/√2 apart
//   period_mm   "period_mm"   —              on paper, in mm at the film's dpi (posters)
//   period_domain "period_domain" —              a fraction of the domain's width (any size)
//                                            instead of period_px
//   line_width  "line_width"  0.3            fraction of a period the line covers, (0, 1)
//   lines       "lines"       "both"         both | plus (s + t) | minus (s − t) diagonals
//   coordinates "coordinates" "global"       global: the diagonals of the two fields' global
//                                            phases | cell: of the cell's (s, t)
//                                            (pattern_frame.h)
//   frequency   "frequency"   "even"         even (Eq. 3) | eigenvalue (Eq. 5)
//   mapping     "mapping"     {a:1, sigma:0.8}  F of Eq. 2 for frequency "eigenvalue"
//   levels      "levels"      "auto"            one level or Eq. 4's blend of two: "one", "blend",
//                                               "auto" (one over global phases; frequency.h)
//   color       "color"       [0.05,0.05,0.05]  the lines, or {"scalar", "map", "range"}
//                                               (pattern_color.h)
//   background  "background"  [0.9,0.9,0.88,1]  between them (alpha 0: lower layers show)
//
// With (a, b) = (s·ns, t·nt), both scaled so one unit is one period on screen, the lines are
// a + b = k and a − b = k: 45° in screen space whatever the cell's proportions (over global
// phases: when both fields' levels give the same period on screen).
#pragma once

#include "shading/color.h"
#include "shading/frequency.h"
#include "shading/layer_params.h"
#include "shading/pattern_color.h"
#include "shading/pattern_frame.h"

namespace tl {

enum class ShearLines { kBoth, kPlus, kMinus };

struct ShearLayer {
  static constexpr const char* kType = "shear";
  double line_width = 0.3;
  ShearLines lines = ShearLines::kBoth;
  PatternScale scale{8, FrequencyMode::kEven, {}};  // period_px, frequency, mapping (frequency.h)
  PatternCoordinates coordinates = PatternCoordinates::kGlobal;  // pattern_frame.h
  PatternColor color{{0.05, 0.05, 0.05}};
  Rgba background{0.9, 0.9, 0.88, 1};  // premultiplied
};

Rgba shade(const ShearLayer& layer, const ShadingPoint& p);
// Reads the keys of the table above (\"type\" and the common keys are layer.h's).
void read_params(JsonReader& r, ShearLayer& layer, const LayerReadContext& context);

}  // namespace tl
