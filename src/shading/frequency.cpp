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

Eta pattern_eta(const ShadingPoint& p, const PatternScale& scale) {
  const FrequencyMode mode = scale.frequency;
  const EigenvalueMapping& mapping = scale.mapping;
  if (mode == FrequencyMode::kEven) return pattern_frequency(p.per_pixel);
  return pattern_frequency(p.per_pixel, mapping(p.eigen.lambda1), mapping(p.eigen.lambda2));
}

}  // namespace tl
