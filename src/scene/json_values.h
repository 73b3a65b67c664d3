// json_values.h — readers of the small values scene files are made of: vectors here, the
// values layers share in shading/layer_params.h; each with the key-path errors of JsonReader.
// Absent keys leave the value as it was.
#pragma once

#include <optional>

#include "core/json_reader.h"
#include "field/vec.h"
#include "shading/layer_params.h"  // the readers of colours, maps, scalars, ranges, mappings

namespace tl {

std::optional<Vec3> read_vec3(JsonReader& r, const char* key);

}  // namespace tl
