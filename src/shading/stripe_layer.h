// stripe_layer.h — stripes along one eigenvector field whose width on screen stays constant
// (Eq. 3, 4) or encodes compression and expansion (Eq. 5).
//
//   parameter   JSON key      default        meaning
//   direction   "direction"   "major"        major: lines of constant t, which follow the major
//                                            field; minor: lines of constant s
//   period_px   "period_px"   8              target period of the stripes on screen, in pixels
//   period_mm   "period_mm"   —              on paper, in mm at the film's dpi (posters)
//   period_domain "period_domain" —              a fraction of the domain's width (any size)
//                                            instead of period_px
//   line_width  "line_width"  0.5            fraction of a period covered by the line, (0, 1)
//   frequency   "frequency"   "even"         even: η of Eq. 3; eigenvalue: η of Eq. 5, scaled
//                                            by the mapped eigenvalue λ̃2 (major) or λ̃1 (minor)
//   mapping     "mapping"     {a:1, sigma:0.8}  F(λ) = a + σ·tanh(λ) of Eq. 2 (frequency
//                                            "eigenvalue" only)
//   levels      "levels"      "auto"         one level or Eq. 4's blend of two: "one", "blend",
//                                            "auto" (one over global phases; frequency.h)
//   coordinates "coordinates" "global"       global: the scene's global phase of the field
//                                            (pattern_frame.h), continuous across cells, stripes
//                                            centred on whole periods; cell: the cell's (s, t),
//                                            as the paper does (seams at hanging nodes)
//   color       "color"       red (major) or blue (minor), the paper's field colours (linear RGB),
//                             or {"scalar", "map", "range"}: coloured by a scalar (pattern_color.h)
//   background  "background"  [0.9,0.9,0.88,1]  between the lines (linear RGBA; alpha 0 lets
//                                            lower layers show through)
//
// Levels (Eq. 4, frequency.h): with u the stripe coordinate (t or s) and η its per-pixel
// derivative, stripes with 2^m0 and 2^(m0+1) per unit of u are blended, m = −log2(η·period).
// Both sets start at u = 0 and end at u = 1, so stripes meet the cell's sides, and the finer set
// contains the coarser one, so zooming fades every other stripe in or out instead of popping.
// Each set is box-filtered over the sample's footprint (exact integral of the square wave), so
// edges are antialiased even at one sample per pixel.
//
// Example: a cell 200 px tall in t (η_t = 1/200) with period 8 → m = log2(25) = 4.64: 16 and 32
// stripes blended 36 : 64, periods 12.5 and 6.25 px.
#pragma once

#include "field/invariants.h"
#include "shading/color.h"
#include "shading/frequency.h"
#include "shading/lanes.h"
#include "shading/layer_params.h"
#include "shading/pattern_color.h"
#include "shading/pattern_frame.h"
#include "shading/shading_batch.h"
#include "shading/shading_point.h"

namespace tl {

enum class StripeDirection { kMajor, kMinor };

struct StripeLayer {
  static constexpr const char* kType = "stripes";
  StripeDirection direction = StripeDirection::kMajor;
  double line_width = 0.5;
  PatternCoordinates coordinates = PatternCoordinates::kGlobal;
  PatternScale scale{8, FrequencyMode::kEven, {}};  // period_px, frequency, mapping (frequency.h)
  PatternColor color{{0.75, 0.08, 0.06}};  // the scene reader gives minor stripes blue unless told
  Rgba background{0.9, 0.9, 0.88, 1.0};    // premultiplied
};

Rgba shade(const StripeLayer& layer, const ShadingPoint& p);
// The same for every sample of a batch (shading_batch.h): lane i gets shade(layer, point_at(b, i)).
void shade(const StripeLayer& layer, const ShadingBatch& batch, LaneColors& out);
// Reads the keys of the table above (\"type\" and the common keys are layer.h's).
void read_params(JsonReader& r, StripeLayer& layer, const LayerReadContext& context);

// Line coverage in [0, 1] of stripe coordinate u with per-pixel derivative eta (> 0), with
// the level blending above; `footprint` is the filter width in pixels; `one`: one level
// (frequency_levels).
double stripe_coverage(double u, double eta, double period_px, double line_width, double footprint,
                       bool one = false);

// The same over a global phase u (periods of its base frequency): the levels are whole multiples
// of the base (n ≥ 1: the base is the coarsest the phase allows) and each stripe is centred on a
// whole period, so the pattern is even in u and continuous where the line field's orientation
// flips (u → −u) or the phase wraps (u → u + k).
// `filter_eta` ≥ 0: the phase's own rate per pixel for the box filter, when the levels' η differs
// from it (a phase that carries Eq. 5); < 0: η itself.
double global_stripe_coverage(double u, double eta, double period_px, double line_width,
                              double footprint, double filter_eta = -1, bool one = false);

// The mean over [u − w/2, u + w/2] of the square wave that is 1 where fract(u) < duty.
double box_filtered_square_wave(double u, double w, double duty);
// The same over all lanes, each lane's bits those of the scalar function.
Lanes box_filtered_square_wave(const Lanes& u, const Lanes& w, double duty);

}  // namespace tl
