#include "shading/shear_layer.h"

#include <string>

#include <algorithm>
#include <cmath>

#include "shading/stripe_layer.h"

namespace tl {

Rgba shade(const ShearLayer& layer, const ShadingPoint& p) {
  const PatternFrame f = pattern_frame(p, layer.coordinates, layer.scale);
  // Named, not a structured binding: clang 14 (the fuzz preset) cannot capture those.
  const LatticeLevels levels = lattice_levels(f, layer.scale);
  const FrequencyLevels& ls = levels.s;
  const FrequencyLevels& lt = levels.t;
  // Over global phases the lines are centred on whole numbers of a ± b, so a sign flip of one
  // phase swaps the two families (seamless for "both").
  const double centre = f.global ? 0.5 * layer.line_width : 0.0;
  const double coverage = blend_levels<double>(ls, lt, [&](double ns, double nt) {
    const double a = f.uv.x * ns + centre, b = f.uv.y * nt;
    // The sample's footprint in lattice units: about one pixel's worth along each diagonal.
    const double w = p.footprint * std::hypot(ls.eta * ns, lt.eta * nt);
    double c = 0;
    if (layer.lines != ShearLines::kMinus)
      c = std::max(c, box_filtered_square_wave(a + b, w, layer.line_width));
    if (layer.lines != ShearLines::kPlus)
      c = std::max(c, box_filtered_square_wave(a - b, w, layer.line_width));
    return c;
  });
  return over(opaque(layer.color.at(p), coverage), layer.background);
}

void read_params(JsonReader& r, ShearLayer& s, const LayerReadContext& context) {
  read_pattern_scale(r, s.scale, context);
  read_pattern_coordinates(r, s.coordinates);
  r.number("line_width", s.line_width, 0, 1, true);
  std::string lines = "both";
  r.string("lines", lines, {"both", "plus", "minus"});
  s.lines = lines == "both"   ? ShearLines::kBoth
            : lines == "plus" ? ShearLines::kPlus
                              : ShearLines::kMinus;
  read_pattern_color(r, "color", s.color);
  s.background = read_rgba(r, "background", s.background);
}

}  // namespace tl
