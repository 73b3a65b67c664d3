// noise_layer.h — isotropic noise for cells without a direction (degenerate cells, §5.2): its
// grain has the same size on screen in every direction, and its density and colour can follow
// the isotropic eigenvalue (λ1 + λ2)/2.
//
//   parameter   JSON key      default           meaning
//   period_px   "period_px"   6                 grain size on screen, pixels (Eq. 3–4)
//   period_mm   "period_mm"   —                 on paper, in mm at the film's dpi (posters)
//   period_domain "period_domain" —                 a fraction of the domain's width (any size)
//                                               instead of period_px
//   frequency   "frequency"   "even"            even (Eq. 3) | eigenvalue: η scaled by
//                                               F((λ1 + λ2)/2) on both axes (Eq. 5)
//   mapping     "mapping"     {a:1, sigma:0.8}  F of Eq. 2
//   levels      "levels"      "auto"            one level or Eq. 4's blend of two: "one", "blend",
//                                               "auto" (blend: noise runs over the cell's (s, t);
//                                               frequency.h)
//   color       "color"       [0.85,0.85,0.8]   bright grains
//   dark        "dark"        [0.25,0.25,0.3]   dark grains
//   contrast    "contrast"    1                 0: flat colour, 1: full range
//
// Value noise on the (s·ns, t·nt) lattice with smooth (quintic) interpolation and two octaves;
// lattice values are a 64-bit hash of the lattice point and the cell, so the same point gives
// the same grain on every run and thread.
#pragma once

#include <cstdint>

#include "shading/color.h"
#include "shading/frequency.h"
#include "shading/layer_params.h"

namespace tl {

struct NoiseLayer {
  static constexpr const char* kType = "noise";
  PatternScale scale{6, FrequencyMode::kEven, {}};  // period_px, frequency, mapping (frequency.h)
  Rgb color{0.85, 0.85, 0.8}, dark{0.25, 0.25, 0.3};
  double contrast = 1;
};

// In [0, 1]; `salt` separates cells.
double value_noise(double x, double y, uint64_t salt);
Rgba shade(const NoiseLayer& layer, const ShadingPoint& p);
// Reads the keys of the table above (\"type\" and the common keys are layer.h's).
void read_params(JsonReader& r, NoiseLayer& layer, const LayerReadContext& context);

}  // namespace tl
