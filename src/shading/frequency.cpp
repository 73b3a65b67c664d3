#include "shading/frequency.h"

#include <algorithm>
#include <cmath>

namespace tl {

FrequencyLevels frequency_levels(double eta, double period_px) {
  FrequencyLevels l;
  if (!(eta > 0) || std::isinf(eta)) return l;  // n0 = 1, f = 0: one period per unit
  l.eta = eta;
  // Clamped so that extreme footprints still give a finite, representable pattern.
  const double m = std::clamp(-std::log2(eta * period_px), -8.0, 40.0);
  const double m0 = std::floor(m);
  l.n0 = std::ldexp(1.0, static_cast<int>(m0));
  l.n1 = 2 * l.n0;
  l.f = m - m0;
  return l;
}

Eta pattern_eta(const SurfaceDerivatives& d, const Eigen2& eigen, const PatternScale& scale) {
  if (scale.frequency == FrequencyMode::kEven) return pattern_frequency(d);
  return pattern_frequency(d, scale.mapping(eigen.lambda1), scale.mapping(eigen.lambda2));
}

Eta pattern_eta(const ShadingPoint& p, const PatternScale& scale) {
  return pattern_eta(p.per_pixel, p.eigen, scale);
}

}  // namespace tl
