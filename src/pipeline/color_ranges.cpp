#include "pipeline/color_ranges.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "field/field_scale.h"

namespace tl {

ScalarRange scalar_range(Scalar scalar, const TensorField2& field, double A, bool symmetric) {
  std::vector<double> values(field.tensors.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    const Eigen2 e = eigen_decompose(field.tensors[i]);
    values[i] = scalar_value(scalar, e, compute_invariants(e, A));
  }
  const std::vector<double> q =
      weighted_quantiles(values, vertex_areas(field.mesh), {kRangeQuantile, 1 - kRangeQuantile});
  double lo = q[0], hi = q[1];
  if (values.empty()) lo = 0, hi = 1;
  // A signed scalar on a diverging map: zero is the middle colour even when the field has one
  // sign only (an all-compressive λ2 uses the cool half), so the colour tells the sign.
  if (symmetric && is_signed(scalar) && (lo < 0 || hi > 0)) {
    const double m = std::max(-lo, hi);
    lo = -m, hi = m;
  }
  if (hi == lo) hi = lo + 1;
  return {lo, hi};
}

void resolve_color_range(ScalarColorLayer& c, const TensorField2& field, double A) {
  if (!c.auto_range) return;
  const ScalarRange r = scalar_range(c.scalar, field, A, is_diverging(c.map));
  c.lo = r.lo, c.hi = r.hi;
}

Scalar quantity_of(Scalar scalar) {
  return scalar == Scalar::kLambda2 ? Scalar::kLambda1 : scalar;
}

void resolve_color_ranges(std::vector<Layer>& layers, ScalarColorLayer* glyph_color,
                          const TensorField2& field, double A) {
  std::vector<ScalarColorLayer*> automatic;
  const auto add = [&](ScalarColorLayer& c) {
    if (!c.auto_range) return;
    resolve_color_range(c, field, A);
    automatic.push_back(&c);
  };
  const auto pattern = [&](PatternColor& c) {
    if (c.by_scalar) add(*c.by_scalar);
  };
  for (Layer& layer : layers)
    std::visit(
        [&](auto& k) {
          using K = std::decay_t<decltype(k)>;
          if constexpr (std::is_same_v<K, ScalarColorLayer>) {
            add(k);
          } else if constexpr (std::is_same_v<K, WeaveLayer>) {
            pattern(k.major_color), pattern(k.minor_color);
          } else if constexpr (requires { k.color.by_scalar; }) {
            pattern(k.color);
          }
        },
        layer.kind);
  if (glyph_color) add(*glyph_color);
  // The union per quantity (one pass: a range met later has only grown within its union).
  for (ScalarColorLayer* c : automatic)
    for (const ScalarColorLayer* other : automatic)
      if (quantity_of(other->scalar) == quantity_of(c->scalar))
        c->lo = std::min(c->lo, other->lo), c->hi = std::max(c->hi, other->hi);
}

void resolve_weight_range(ScalarWeight& w, const TensorField2& field, double A) {
  if (!w.auto_range) return;
  const ScalarRange r = scalar_range(w.scalar, field, A, false);
  w.lo = r.lo, w.hi = r.hi;
}

}  // namespace tl
