#include "shading/surface_derivatives.h"

#include <cmath>

namespace tl {

Eta pattern_frequency(const SurfaceDerivatives& d, double l1, double l2) {
  // √(x² + y²), not hypot: per-pixel derivatives are far from overflow, and glibc's hypot was
  // 11 % of a Fig. 4c render's samples (perf), where every pattern layer asks for η.
  const double sx = d.ds_dx * l1, sy = d.ds_dy * l1, tx = d.dt_dx * l2, ty = d.dt_dy * l2;
  return {std::sqrt(sx * sx + sy * sy), std::sqrt(tx * tx + ty * ty)};
}

}  // namespace tl
