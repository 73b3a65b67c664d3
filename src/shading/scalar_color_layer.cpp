#include "shading/scalar_color_layer.h"

namespace tl {

Rgba shade(const ScalarColorLayer& layer, const ShadingPoint& p) {
  const double v = scalar_value(layer.scalar, p.eigen, p.invariants);
  const double x = layer.hi > layer.lo ? (v - layer.lo) / (layer.hi - layer.lo) : 0.5;
  return opaque(evaluate(layer.map, x));
}

void read_params(JsonReader& r, ScalarColorLayer& c, const LayerReadContext&) {
  read_scalar_name(r, c.scalar);
  c.map = read_color_map(r, c.map);
  read_range(r, c.auto_range, c.lo, c.hi);
}

}  // namespace tl
