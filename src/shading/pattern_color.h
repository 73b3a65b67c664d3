// pattern_color.h — the colour of a pattern's lines or threads: fixed, or a scalar of the tensor
// through a colour map (§5.2.2 "Color Mapping": the paper colours its textures themselves).
//
//   "color": [0.75, 0.08, 0.06]                                 linear RGB, the same everywhere
//   "color": {"scalar": "lambda1", "map": "cool-warm", "range": "auto"}
//                                                               the scalar at the sample through
//                                                               the map (scalar_color_layer.h;
//                                                               "auto" resolved over the field)
//
// Example: the major field's stripes coloured by λ1 and the minor field's by λ2 on a diverging
// map centred on zero: where both are compressive the weave of lines is blue, where the
// eigenvalues differ in sign the two colours mix (Fig. 6a).
#pragma once

#include <optional>

#include "core/json_reader.h"
#include "shading/color.h"
#include "shading/scalar_color_layer.h"
#include "shading/shading_point.h"

namespace tl {

struct PatternColor {
  Rgb rgb;
  std::optional<ScalarColorLayer> by_scalar = {};  // given: the colour comes from the scalar

  Rgb at(const ShadingPoint& p) const;
};

// Reads `key` as above (left unchanged when absent).
// color.at(point_at(batch, i)) for every sample i of a batch (alpha 1).
void pattern_colors(const PatternColor& color, const ShadingBatch& batch, LaneColors& out);

void read_pattern_color(JsonReader& r, const char* key, PatternColor& color);

}  // namespace tl
