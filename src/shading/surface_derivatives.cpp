#include "shading/surface_derivatives.h"

#include <cmath>

namespace tl {

Eta pattern_frequency(const SurfaceDerivatives& d, double l1, double l2) {
  return {std::hypot(d.ds_dx * l1, d.ds_dy * l1), std::hypot(d.dt_dx * l2, d.dt_dy * l2)};
}

}  // namespace tl
