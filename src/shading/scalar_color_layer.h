// scalar_color_layer.h — colour by a scalar of the tensor (§5.2.2 "Color Mapping").
//
//   parameter  JSON key   default     meaning
//   scalar     "scalar"   "tauR"      any of field/scalar.h: lambda1, lambda2, tau, tauR (Eq. 1),
//                                     det, trace, von_mises, tresca, max_principal,
//                                     max_abs_principal, hydrostatic
//   map        "map"      "viridis"   viridis | cividis | cool-warm | blue-red | light-dark-blue |
//                                     gray
//   range      "range"    "auto"      [lo, hi], or "auto": the scalar's area-weighted 1st to 99th
//                                     percentile over the domain (symmetric about 0 for signed
//                                     scalars with a diverging map, so 0 stays the middle
//                                     colour; pipeline/color_ranges.h)
//
// As a base layer it colours the domain; with "blend": "multiply" on a layer above patterns it
// tints them (the paper blends colour over its textures).
#pragma once

#include "field/scalar.h"
#include "shading/color_map.h"
#include "shading/layer_params.h"
#include "shading/shading_batch.h"
#include "shading/shading_point.h"

namespace tl {

struct ScalarColorLayer {
  static constexpr const char* kType = "color";
  Scalar scalar = Scalar::kTauR;
  ColorMap map = ColorMap::kViridis;
  bool auto_range = true;
  double lo = 0, hi = 1;  // resolved before rendering when auto_range
};

Rgba shade(const ScalarColorLayer& layer, const ShadingPoint& p);
// The same for every sample of a batch (shading_batch.h): lane i gets shade(layer, point_at(b, i)).
void shade(const ScalarColorLayer& layer, const ShadingBatch& batch, LaneColors& out);

// Reads the keys of the table above (\"type\" and the common keys are layer.h's).
void read_params(JsonReader& r, ScalarColorLayer& layer, const LayerReadContext& context);

}  // namespace tl
