#include "shading/shear_layer.h"

#include <string>

#include <algorithm>
#include <cmath>

#include "shading/stripe_layer.h"

namespace tl {

Rgba shade(const ShearLayer& layer, const ShadingPoint& p) {
  const Eta eta = pattern_eta(p, layer.scale);
  const FrequencyLevels ls = frequency_levels(eta.s, layer.scale.period_px);
  const FrequencyLevels lt = frequency_levels(eta.t, layer.scale.period_px);
  const double coverage = blend_levels<double>(ls, lt, [&](double ns, double nt) {
    const double a = p.st.x * ns, b = p.st.y * nt;
    // The sample's footprint in lattice units: about one pixel's worth along each diagonal.
    const double w = p.footprint * std::hypot(ls.eta * ns, lt.eta * nt);
    double c = 0;
    if (layer.lines != ShearLines::kMinus)
      c = std::max(c, box_filtered_square_wave(a + b, w, layer.line_width));
    if (layer.lines != ShearLines::kPlus)
      c = std::max(c, box_filtered_square_wave(a - b, w, layer.line_width));
    return c;
  });
  return over(opaque(layer.color, coverage), layer.background);
}

void read_params(JsonReader& r, ShearLayer& s, const LayerReadContext& context) {
  read_pattern_scale(r, s.scale, context);
  r.number("line_width", s.line_width, 0, 1, true);
  std::string lines = "both";
  r.string("lines", lines, {"both", "plus", "minus"});
  s.lines = lines == "both"   ? ShearLines::kBoth
            : lines == "plus" ? ShearLines::kPlus
                              : ShearLines::kMinus;
  s.color = read_rgb(r, "color", s.color);
  s.background = read_rgba(r, "background", s.background);
}

}  // namespace tl
