#include "shading/knit_layer.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tl {
namespace {

// One stitch, in units of the wale's width: x across in [−½, ½], y along in [0, ½) and beyond
// (the legs reach into the next stitch). Stitches are half as tall as wide, so that legs leaning
// 45° (the shear directions) chain into unbroken columns of V's — the wales, which read as lines
// along the major field from afar — while neighbouring wales stay apart (each leg reaches at most
// 0.48 across from the wale's middle).
double stitch_height(double x, double y, double leg_angle) {
  constexpr double kHalfWidth = 0.12, kHalfLength = 0.4;
  double h = 0;
  for (double side : {-1.0, 1.0}) {
    const double cx = 0.18 * side, cy = 0.3;
    const double a = side * leg_angle;  // the V opens along +y
    const double dx = x - cx, dy = y - cy;
    const double u = std::cos(a) * dx - std::sin(a) * dy;  // across the leg
    const double v = std::sin(a) * dx + std::cos(a) * dy;  // along the leg
    const double r2 = (u / kHalfWidth) * (u / kHalfWidth) + (v / kHalfLength) * (v / kHalfLength);
    if (r2 < 1) {
      const double fibre = 0.85 + 0.15 * std::sin(v * 60 + side);
      h = std::max(h, std::sqrt(1 - r2) * fibre);
    }
  }
  return h;
}

}  // namespace

double knit_height(const KnitLayer& layer, double along, double across) {
  const double leg = layer.leg_angle_degrees * std::numbers::pi / 180;
  // Two stitches per period along the wale (each half as tall as the wale is wide).
  const double x = across - std::floor(across) - 0.5;
  const double y = 0.5 * (2 * along - std::floor(2 * along));
  // This stitch, and the legs of the one below reaching up into this one.
  return std::max(stitch_height(x, y, leg), stitch_height(x, y + 0.5, leg));
}

Rgba shade(const KnitLayer& layer, const ShadingPoint& p) {
  const PatternFrame f = pattern_frame(p, layer.coordinates, layer.scale);
  // Named, not a structured binding: clang 14 (the fuzz preset) cannot capture those.
  const LatticeLevels levels = lattice_levels(f, layer.scale);
  const FrequencyLevels& ls = levels.s;
  const FrequencyLevels& lt = levels.t;
  return blend_levels<Rgba>(ls, lt, [&](double ns, double nt) {
    const double h = knit_height(layer, f.uv.x * ns, f.uv.y * nt + f.centre);
    if (h <= 0) return layer.background;
    return opaque((0.2 + 0.8 * h) * layer.color.at(p));
  });
}

void read_params(JsonReader& r, KnitLayer& k, const LayerReadContext& context) {
  read_pattern_scale(r, k.scale, context);
  read_pattern_coordinates(r, k.coordinates);
  r.number("leg_angle", k.leg_angle_degrees, 0, 60);
  read_pattern_color(r, "color", k.color);
  k.background = read_rgba(r, "background", k.background);
}

}  // namespace tl
