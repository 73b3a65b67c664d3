#include "shading/pattern_color.h"

#include "shading/layer_params.h"

namespace tl {

Rgb PatternColor::at(const ShadingPoint& p) const {
  if (!by_scalar) return rgb;
  const Rgba c = shade(*by_scalar, p);
  return {c.r, c.g, c.b};
}

void pattern_colors(const PatternColor& color, const ShadingBatch& b, LaneColors& out) {
  if (color.by_scalar) {
    shade(*color.by_scalar, b, out);
    return;
  }
  out.r.fill(color.rgb.r), out.g.fill(color.rgb.g), out.b.fill(color.rgb.b), out.a.fill(1.0);
}

void read_pattern_color(JsonReader& r, const char* key, PatternColor& color) {
  if (!r.has_object(key)) {
    color.rgb = read_rgb(r, key, color.rgb);
    return;
  }
  JsonReader c = r.object(key);
  ScalarColorLayer by;
  by.map = ColorMap::kCoolWarm;  // the usual case: a signed eigenvalue
  read_params(c, by, LayerReadContext{});
  c.finish();
  color.by_scalar = by;
}

}  // namespace tl
