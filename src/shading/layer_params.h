// layer_params.h — readers of the values layers are made of (colours, colour maps, scalar
// names and ranges, the eigenvalue mapping, a pattern's scale), each with the key-path errors
// of JsonReader. Absent keys leave the value as it was. Each layer kind reads its own keys
// with these (read_params in its file), so a new kind needs no change to the scene reader.
//
//   JsonReader r = ...;                 // {"period_px": 12, "color": [0.8, 0.1, 0.1]}
//   read_pattern_scale(r, stripes.scale, context);
//   stripes.color = read_rgb(r, "color", stripes.color);
#pragma once

#include "core/json_reader.h"
#include "field/invariants.h"
#include "field/scalar.h"
#include "shading/color.h"
#include "shading/color_map.h"
#include "shading/frequency.h"

namespace tl {

// What a layer's reader needs beyond its own keys.
struct LayerReadContext {
  double dpi = 300;  // for "period_mm"
};

// Linear RGBA in the file, premultiplied in memory.
Rgba read_rgba(JsonReader& r, const char* key, Rgba value);
Rgb read_rgb(JsonReader& r, const char* key, Rgb value);
ColorMap read_color_map(JsonReader& r, ColorMap value);
void read_mapping(JsonReader& r, EigenvalueMapping& mapping);
// "period_px" or "period_mm", "frequency", "mapping" (frequency.h's PatternScale).
void read_pattern_scale(JsonReader& r, PatternScale& scale, const LayerReadContext& context);
void read_period(JsonReader& r, double& period_px, double dpi);
void read_scalar_name(JsonReader& r, Scalar& out);
void read_range(JsonReader& r, bool& auto_range, double& lo, double& hi);

}  // namespace tl
