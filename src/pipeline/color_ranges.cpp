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
  const bool is_signed = scalar == Scalar::kLambda1 || scalar == Scalar::kLambda2 ||
                         scalar == Scalar::kDet || scalar == Scalar::kTrace;
  if (symmetric && is_signed && (lo < 0 || hi > 0)) {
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

void resolve_color_ranges(std::vector<Layer>& layers, const TensorField2& field, double A) {
  const auto pattern = [&](PatternColor& c) {
    if (c.by_scalar) resolve_color_range(*c.by_scalar, field, A);
  };
  for (Layer& layer : layers)
    std::visit(
        [&](auto& k) {
          using K = std::decay_t<decltype(k)>;
          if constexpr (std::is_same_v<K, ScalarColorLayer>) {
            resolve_color_range(k, field, A);
          } else if constexpr (std::is_same_v<K, WeaveLayer>) {
            pattern(k.major_color), pattern(k.minor_color);
          } else if constexpr (requires { k.color.by_scalar; }) {
            pattern(k.color);
          }
        },
        layer.kind);
}

void resolve_weight_range(ScalarWeight& w, const TensorField2& field, double A) {
  if (!w.auto_range) return;
  const ScalarRange r = scalar_range(w.scalar, field, A, false);
  w.lo = r.lo, w.hi = r.hi;
}

}  // namespace tl
