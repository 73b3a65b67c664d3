#include "shading/shear_layer.h"

#include <algorithm>
#include <cmath>

#include "shading/stripe_layer.h"

namespace tl {

Rgba shade_shear(const ShearLayer& layer, const ShadingPoint& p) {
  const Eta eta = pattern_eta(p, layer.frequency, layer.mapping);
  const FrequencyLevels ls = frequency_levels(eta.s, layer.period_px);
  const FrequencyLevels lt = frequency_levels(eta.t, layer.period_px);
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

}  // namespace tl
