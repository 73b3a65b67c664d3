// weave_layer.h — a bidirectional weave (paper Fig. 7a): threads along the major field (bands of
// constant t) and along the minor field (bands of constant s) pass over and under each other,
// so both eigenvector fields show at once.
//
//   parameter     JSON key        default          meaning
//   period_px     "period_px"     10               thread spacing on screen, pixels (Eq. 3–4)
//   period_mm     "period_mm"     —                on paper, in mm at the film's dpi (posters)
//   period_domain "period_domain" —                a fraction of the domain's width (any size)
//                                                  instead of period_px
//   thread_width  "thread_width"  0.8              fraction of a period a thread covers, (0, 1]
//   twill         "twill"         0                0: plain weave (over one, under one); n ≥ 2:
//                                                  an n/1 twill (over n − 1, under one), diagonal
//                                                  ribs
//   coordinates   "coordinates"   "global"         global: the two fields' global phases as the
//                                                  thread coordinates | cell: the cell's (s, t)
//                                                  (pattern_frame.h)
//   frequency     "frequency"     "even"           even (Eq. 3) | eigenvalue (Eq. 5)
//   mapping       "mapping"       {a:1, sigma:0.8} F of Eq. 2 for frequency "eigenvalue"
//   levels        "levels"        "auto"           one level or Eq. 4's blend of two: "one",
//                                                  "blend", "auto" (one over global phases;
//                                                  frequency.h)
//   major_color   "major_color"   [0.75,0.08,0.06] threads following the major field
//   minor_color   "minor_color"   [0.08,0.2,0.75]  threads following the minor field (either:
//                                                   or {"scalar", "map", "range"}, pattern_color.h)
//   background    "background"    [0.05,0.05,0.05,1]  the gaps between threads
//
// In lattice cell (i, j) = (⌊s·ns⌋, ⌊t·nt⌋) the major thread is on top when (i + j) is even
// (plain) or (i + j) mod n ≠ 0 (twill). Over global phases threads are centred on whole
// numbers, so a thread's index is its phase rounded, and a sign flip of the phase (the cut from
// a degenerate point) keeps every index's parity: the over/under order of a plain weave holds
// there. Where the phase jumps by a whole period (the cut from a fork, where a thread ends) the
// parity of the threads beyond switches: the plain weave shifts by one crossing along that
// cut, which reads as the thread that ended. Twills' ribs change direction across a sign flip.
// Threads are shaded as cylinders (brightest along their middle) and dip where they pass under.
// Levels blend bilinearly in s and t (Eq. 4).
#pragma once

#include "shading/color.h"
#include "shading/frequency.h"
#include "shading/layer_params.h"
#include "shading/pattern_color.h"
#include "shading/pattern_frame.h"

namespace tl {

struct WeaveLayer {
  static constexpr const char* kType = "weave";
  double thread_width = 0.8;
  int twill = 0;
  PatternScale scale{10, FrequencyMode::kEven, {}};  // period_px, frequency, mapping (frequency.h)
  PatternCoordinates coordinates = PatternCoordinates::kGlobal;  // pattern_frame.h
  PatternColor major_color{{0.75, 0.08, 0.06}}, minor_color{{0.08, 0.2, 0.75}};
  Rgba background{0.05, 0.05, 0.05, 1};  // premultiplied
};

// The weave at lattice coordinates (a, b) = (s·ns, t·nt), with the threads' colours there.
Rgba weave_pattern(const WeaveLayer& layer, double a, double b, const Rgb& major_color,
                   const Rgb& minor_color);
Rgba shade(const WeaveLayer& layer, const ShadingPoint& p);
// Reads the keys of the table above (\"type\" and the common keys are layer.h's).
void read_params(JsonReader& r, WeaveLayer& layer, const LayerReadContext& context);

}  // namespace tl
