#include "shading/stripe_layer.h"

#include <string>

#include "core/error.h"
#include "shading/weave_layer.h"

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
  if (std::isinf(eta)) return line_width;  // infinitely dense: the mean
  const FrequencyLevels l = frequency_levels(eta, period_px);
  const auto level = [&](double n) {  // n stripes per unit of u
    return box_filtered_square_wave(u * n, l.eta * n * footprint, line_width);
  };
  return (1 - l.f) * level(l.n0) + l.f * level(l.n1);
}

double global_stripe_coverage(double u, double eta, double period_px, double line_width,
                              double footprint, double filter_eta) {
  if (std::isinf(eta)) return line_width;
  const FrequencyLevels l = pattern_levels(eta, period_px, true);
  const double rate = filter_eta >= 0 ? filter_eta : l.eta;
  const auto level = [&](double n) {
    return box_filtered_square_wave(u * n + 0.5 * line_width, rate * n * footprint, line_width);
  };
  return (1 - l.f) * level(l.n0) + l.f * level(l.n1);
}

Rgba shade(const StripeLayer& layer, const ShadingPoint& p) {
  const bool major = layer.direction == StripeDirection::kMajor;
  if (layer.coordinates == PatternCoordinates::kGlobal && p.has_phase[major ? 1 : 0]) {
    const Eta eta = global_phase_eta(p, layer.scale);
    // Levels from η (Eq. 5 folded in), the filter from how fast the phase really runs here (they
    // differ where the phase itself carries Eq. 5: its sparse stripes are not blurred).
    const Eta rate = memo_frequency(p, p.phase_per_pixel);
    const double coverage = global_stripe_coverage(
        major ? p.phase.y : p.phase.x, major ? eta.t : eta.s, layer.scale.period_px,
        layer.line_width, p.footprint, major ? rate.t : rate.s);
    return over(opaque(layer.color.at(p), coverage), layer.background);
  }
  const Eta eta = pattern_eta(p, layer.scale);
  const double u = major ? p.st.y : p.st.x;
  const double coverage = stripe_coverage(u, major ? eta.t : eta.s, layer.scale.period_px,
                                          layer.line_width, p.footprint);
  return over(opaque(layer.color.at(p), coverage), layer.background);
}

void read_params(JsonReader& r, StripeLayer& s, const LayerReadContext& context) {
  std::string direction = "major";
  r.string("direction", direction, {"major", "minor"});
  s.direction = direction == "major" ? StripeDirection::kMajor : StripeDirection::kMinor;
  if (s.direction == StripeDirection::kMinor) s.color.rgb = WeaveLayer{}.minor_color.rgb;
  read_pattern_scale(r, s.scale, context);
  r.number("line_width", s.line_width, 0, 1, true);
  if (s.line_width >= 1)
    throw InputError("", r.path() + ".line_width", "expected a number in (0, 1), got 1", "");
  read_pattern_coordinates(r, s.coordinates);
  read_pattern_color(r, "color", s.color);
  s.background = read_rgba(r, "background", s.background);
}

}  // namespace tl
