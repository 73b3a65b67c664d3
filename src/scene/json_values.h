// json_values.h — readers of the small values scene files are made of (vectors, colours,
// colour maps, scalar names and ranges, the eigenvalue mapping, pattern frequencies), each
// with the key-path errors of JsonReader. Absent keys leave the value as it was.
#pragma once

#include <optional>

#include "core/json_reader.h"
#include "field/invariants.h"
#include "field/vec.h"
#include "shading/color.h"
#include "shading/color_map.h"
#include "shading/frequency.h"
#include "shading/scalar_color_layer.h"

namespace tl {

std::optional<Vec3> read_vec3(JsonReader& r, const char* key);
// Linear RGBA in the file, premultiplied in memory.
Rgba read_rgba(JsonReader& r, const char* key, Rgba value);
Rgb read_rgb(JsonReader& r, const char* key, Rgb value);
ColorMap read_color_map(JsonReader& r, ColorMap value);
void read_mapping(JsonReader& r, EigenvalueMapping& mapping);
void read_frequency(JsonReader& r, FrequencyMode& mode, EigenvalueMapping& mapping);
void read_period(JsonReader& r, double& period_px, double dpi);
void read_scalar_name(JsonReader& r, Scalar& out);
void read_range(JsonReader& r, bool& auto_range, double& lo, double& hi);
void read_scalar_color(JsonReader& r, ScalarColorLayer& c);

}  // namespace tl
