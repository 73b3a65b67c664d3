#include "shading/scalar_color_layer.h"

namespace tl {

Rgba shade(const ScalarColorLayer& layer, const ShadingPoint& p) {
  const double v = scalar_value(layer.scalar, p.eigen, p.invariants);
  const double x = layer.hi > layer.lo ? (v - layer.lo) / (layer.hi - layer.lo) : 0.5;
  return opaque(evaluate(layer.map, x));
}

void shade(const ScalarColorLayer& layer, const ShadingBatch& b, LaneColors& out) {
  // The maps are table look-ups: lane by lane (the samples' scalars are already analysed).
  for (std::size_t i = 0; i < static_cast<std::size_t>(b.count); ++i) {
    Eigen2 e;
    e.lambda1 = b.lambda1[i], e.lambda2 = b.lambda2[i];
    const Invariants inv{b.tau[i], b.tau_r[i], b.det[i], b.trace[i]};
    const double v = scalar_value(layer.scalar, e, inv);
    const double x = layer.hi > layer.lo ? (v - layer.lo) / (layer.hi - layer.lo) : 0.5;
    const Rgba c = opaque(evaluate(layer.map, x));
    out.r[i] = c.r, out.g[i] = c.g, out.b[i] = c.b, out.a[i] = c.a;
  }
}

void read_params(JsonReader& r, ScalarColorLayer& c, const LayerReadContext&) {
  read_scalar_name(r, c.scalar);
  c.map = read_color_map(r, c.map);
  read_range(r, c.auto_range, c.lo, c.hi);
}

}  // namespace tl
