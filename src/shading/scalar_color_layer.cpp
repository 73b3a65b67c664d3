#include "shading/scalar_color_layer.h"

namespace tl {

Rgba shade_scalar_color(const ScalarColorLayer& layer, const ShadingPoint& p) {
  const double v = scalar_value(layer.scalar, p.eigen, p.invariants);
  const double x = layer.hi > layer.lo ? (v - layer.lo) / (layer.hi - layer.lo) : 0.5;
  return opaque(evaluate(layer.map, x));
}

}  // namespace tl
