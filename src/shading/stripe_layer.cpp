#include "shading/stripe_layer.h"

#include <algorithm>
#include <cmath>

namespace tl {
namespace {

// ∫₀ˣ of the square wave: whole periods contribute `duty` each, the last partial one
// min(fract, duty).
double square_wave_integral(double x, double duty) {
  const double whole = std::floor(x);
  return whole * duty + std::min(x - whole, duty);
}

}  // namespace

double box_filtered_square_wave(double u, double w, double duty) {
  if (w < 1e-9) return u - std::floor(u) < duty ? 1.0 : 0.0;
  const double a = u - 0.5 * w, b = u + 0.5 * w;
  return std::clamp((square_wave_integral(b, duty) - square_wave_integral(a, duty)) / w, 0.0, 1.0);
}

double stripe_coverage(double u, double eta, double period_px, double line_width,
                       double footprint) {
  // m = −log2(η·period): 2^m stripes per unit of u make `period_px` on screen. It is clamped
  // so that a vanishing or huge η (a degenerate Jacobian) still gives a finite pattern.
  if (std::isinf(eta)) return line_width;  // infinitely dense: the mean
  if (!(eta > 0)) eta = 0;                  // NaN, negative or zero: unfiltered, one level
  double m = eta > 0 ? -std::log2(eta * period_px) : 0.0;
  m = std::clamp(m, -8.0, 40.0);
  const double m0 = std::floor(m), f = m - m0;
  const auto level = [&](double lvl) {
    const double n = std::ldexp(1.0, static_cast<int>(lvl));  // stripes per unit of u
    return box_filtered_square_wave(u * n, eta * n * footprint, line_width);
  };
  return (1 - f) * level(m0) + f * level(m0 + 1);
}

Rgba shade_stripes(const StripeLayer& layer, const ShadingPoint& p) {
  const bool major = layer.direction == StripeDirection::kMajor;
  double lambda_scale = 1.0;
  if (layer.frequency == FrequencyMode::kEigenvalue)
    lambda_scale = layer.mapping(major ? p.eigen.lambda2 : p.eigen.lambda1);
  const Eta eta = pattern_frequency(p.per_pixel, lambda_scale, lambda_scale);
  const double u = major ? p.st.y : p.st.x;
  const double coverage =
      stripe_coverage(u, major ? eta.t : eta.s, layer.period_px, layer.line_width, p.footprint);
  return over(opaque(layer.color, coverage), layer.background);
}

}  // namespace tl
