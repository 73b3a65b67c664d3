#include "pipeline/color_ranges.h"

#include <algorithm>
#include <cmath>

namespace tl {

ScalarRange scalar_range(Scalar scalar, const TensorField2& field, double A, bool symmetric) {
  double lo = INFINITY, hi = -INFINITY;
  for (const SymTensor2& t : field.tensors) {
    const Eigen2 e = eigen_decompose(t);
    const double v = scalar_value(scalar, e, compute_invariants(e, A));
    lo = std::min(lo, v), hi = std::max(hi, v);
  }
  if (!(lo <= hi)) lo = 0, hi = 1;  // an empty field
  if (symmetric && lo < 0 && hi > 0) {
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
  for (Layer& layer : layers)
    if (auto* color = std::get_if<ScalarColorLayer>(&layer.kind))
      resolve_color_range(*color, field, A);
}

void resolve_weight_range(ScalarWeight& w, const TensorField2& field, double A) {
  if (!w.auto_range) return;
  const ScalarRange r = scalar_range(w.scalar, field, A, false);
  w.lo = r.lo, w.hi = r.hi;
}

}  // namespace tl
