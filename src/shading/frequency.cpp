#include "shading/frequency.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>

namespace tl {

FrequencyLevels frequency_levels(double eta, double period_px, bool one) {
  FrequencyLevels l;
  if (!(eta > 0) || std::isinf(eta)) return l;  // n0 = 1, f = 0: one period per unit
  l.eta = eta;
  // Clamped so that extreme footprints still give a finite, representable pattern.
  const double m = std::clamp(-std::log2(eta * period_px), -8.0, 40.0);
  const double m0 = std::floor(m);
  // 2^m0, exactly std::ldexp(1.0, m0), built from its exponent bits (m0 ∈ [−8, 40]): ldexp's
  // library call was 2 % of a Fig. 4c render.
  l.n0 = std::bit_cast<double>(static_cast<uint64_t>(static_cast<int>(m0) + 1023) << 52);
  l.n1 = 2 * l.n0;
  l.f = m - m0;
  if (one) l.f = std::clamp((l.f - 0.5) * 10 + 0.5, 0.0, 1.0);  // 1/20 octave either side of ½
  return l;
}

Eta pattern_eta(const ShadingPoint& p, const SurfaceDerivatives& d, const PatternScale& scale) {
  const Eta even = memo_frequency(p, d);
  if (scale.frequency == FrequencyMode::kEven) return even;
  // η scales with F (Eq. 5); F > 0 (validated), so |F·d| = F·|d|.
  return {even.s * memo_mapped(p, scale.mapping, true),
          even.t * memo_mapped(p, scale.mapping, false)};
}

Eta pattern_eta(const ShadingPoint& p, const PatternScale& scale) {
  return pattern_eta(p, p.per_pixel, scale);
}

Eta memo_frequency(const ShadingPoint& p, const SurfaceDerivatives& d) {
  ShadingMemo& m = p.memo;
  const auto same = [&](const SurfaceDerivatives& a) {
    return a.ds_dx == d.ds_dx && a.ds_dy == d.ds_dy && a.dt_dx == d.dt_dx && a.dt_dy == d.dt_dy;
  };
  for (int i = 0; i < m.rate_count; ++i)
    if (same(m.rates[i].of)) return m.rates[i].eta;
  const Eta eta = pattern_frequency(d);
  const int slot = m.rate_count < 2 ? m.rate_count++ : 1;
  m.rates[slot] = {d, eta};
  return eta;
}

double memo_mapped(const ShadingPoint& p, const EigenvalueMapping& mapping, bool major) {
  ShadingMemo& m = p.memo;
  if (!m.has_tanh || m.tanh_ref != mapping.lambda_ref || m.tanh_lambda1 != p.eigen.lambda1 ||
      m.tanh_lambda2 != p.eigen.lambda2) {
    m.tanh_ref = mapping.lambda_ref;
    m.tanh_lambda1 = p.eigen.lambda1, m.tanh_lambda2 = p.eigen.lambda2;
    m.tanh1 = std::tanh(p.eigen.lambda1 / mapping.lambda_ref);
    m.tanh2 = std::tanh(p.eigen.lambda2 / mapping.lambda_ref);
    m.has_tanh = true;
  }
  return mapping.a + mapping.sigma * (major ? m.tanh1 : m.tanh2);
}

}  // namespace tl
