// layer_json.h — the scene keys that describe what is drawn: a layer (every kind of
// src/shading/layer.h), the glyphs and the post-processing.
#pragma once

#include "core/json_reader.h"
#include "scene/scene_desc.h"

namespace tl {

// `dpi` converts period_mm to pixels.
void read_layer(JsonReader r, Layer& layer, double dpi);
void read_glyphs(JsonReader r, GlyphsDesc& glyphs);
void read_post(JsonReader r, PostDesc& post);

}  // namespace tl
