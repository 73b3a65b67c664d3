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

[[gnu::always_inline]] inline Lanes square_wave_integral(const Lanes& x, double duty) {
  const Lanes whole = floor_of(x);
  return whole * duty + min_of(x - whole, Lanes(duty));
}

// Mapped eigenvalues for the layers that ask for them (Eq. 5), else none.
struct MappedLanes {
  LaneDoubles f1, f2;
};

}  // namespace

Lanes box_filtered_square_wave(const Lanes& u, const Lanes& w, double duty) {
  const Lanes point = select(u - floor_of(u) < duty, Lanes(1.0), Lanes(0.0));
  const Lanes a = u - 0.5 * w, b = u + 0.5 * w;
  const Lanes box =
      clamp_to((square_wave_integral(b, duty) - square_wave_integral(a, duty)) / w, 0.0, 1.0);
  return select(w < 1e-9, point, box);
}

double box_filtered_square_wave(double u, double w, double duty) {
  if (w < 1e-9) return u - std::floor(u) < duty ? 1.0 : 0.0;
  const double a = u - 0.5 * w, b = u + 0.5 * w;
  return std::clamp((square_wave_integral(b, duty) - square_wave_integral(a, duty)) / w, 0.0, 1.0);
}

double stripe_coverage(double u, double eta, double period_px, double line_width, double footprint,
                       bool one) {
  if (std::isinf(eta)) return line_width;  // infinitely dense: the mean
  const FrequencyLevels l = frequency_levels(eta, period_px, one);
  const auto level = [&](double n) {  // n stripes per unit of u
    return box_filtered_square_wave(u * n, l.eta * n * footprint, line_width);
  };
  return (1 - l.f) * level(l.n0) + l.f * level(l.n1);
}

double global_stripe_coverage(double u, double eta, double period_px, double line_width,
                              double footprint, double filter_eta, bool one) {
  if (std::isinf(eta)) return line_width;
  const FrequencyLevels l = pattern_levels(eta, period_px, true, one);
  const double rate = filter_eta >= 0 ? filter_eta : l.eta;
  const auto level = [&](double n) {
    return box_filtered_square_wave(u * n + 0.5 * line_width, rate * n * footprint, line_width);
  };
  return (1 - l.f) * level(l.n0) + l.f * level(l.n1);
}

Rgba shade(const StripeLayer& layer, const ShadingPoint& p) {
  const bool major = layer.direction == StripeDirection::kMajor;
  if (layer.coordinates == PatternCoordinates::kGlobal && p.has_phase[major ? 1 : 0]) {
    const Eta eta = global_phase_level_eta(p, layer.scale);
    // Levels from the phase's nominal η (Eq. 5 folded in), the filter from how fast the phase
    // really runs here (they differ where the phase itself carries Eq. 5: its sparse stripes
    // are not blurred).
    const Eta rate = memo_frequency(p, p.phase_per_pixel);
    const double coverage = global_stripe_coverage(
        major ? p.phase.y : p.phase.x, major ? eta.t : eta.s, layer.scale.period_px,
        layer.line_width, p.footprint, major ? rate.t : rate.s, layer.scale.one_level(true));
    return over(opaque(layer.color.at(p), coverage), layer.background);
  }
  const Eta eta = pattern_eta(p, layer.scale);
  const double u = major ? p.st.y : p.st.x;
  const double coverage =
      stripe_coverage(u, major ? eta.t : eta.s, layer.scale.period_px, layer.line_width,
                      p.footprint, layer.scale.one_level(false));
  return over(opaque(layer.color.at(p), coverage), layer.background);
}

void shade(const StripeLayer& layer, const ShadingBatch& b, LaneColors& out) {
  const bool major = layer.direction == StripeDirection::kMajor;
  const bool eigenvalue = layer.scale.frequency == FrequencyMode::kEigenvalue;
  const auto count = static_cast<std::size_t>(b.count);
  if (count == 0) return;  // nothing to shade (and no sample 0 to pad with)
  const auto on_phase = [&](std::size_t i) {
    return layer.coordinates == PatternCoordinates::kGlobal &&
           (major ? b.has_phase_major[i] : b.has_phase_minor[i]);
  };
  const auto nominal_rate = [&](std::size_t i) {
    return b.phase_rate[major ? 1 : 0] * b.pixel_world[i];
  };
  const auto reference_of = [&](std::size_t i) {
    return major ? b.reference_major[i] : b.reference_minor[i];
  };
  // Over a phase that carries Eq. 5 itself, at its nominal rate, η is that rate: F is not read.
  const auto at_nominal_rate = [&](std::size_t i) {
    return on_phase(i) && nominal_rate(i) > 0 && reference_of(i) > 0;
  };
  // F(λ) of Eq. 2 (two tanh a sample: 8 % of a poster's samples) only when a lane reads it (not
  // in the default scene or Fig. 4c, whose phases carry Eq. 5).
  MappedLanes mapped;
  bool reads_mapped = false;
  for (std::size_t i = 0; i < count && eigenvalue && !reads_mapped; ++i)
    reads_mapped = !at_nominal_rate(i);
  if (reads_mapped) mapped_eigenvalues(b, layer.scale.mapping, mapped.f1, mapped.f2);
  // Per sample, as the scalar shade() above: which coordinates, η, the filter's rate and the
  // levels (log2 has no exact vector form).
  LaneDoubles u, rate, n0, n1, f;
  std::array<bool, kBatchLanes> global{}, infinite{};
  const bool one_global = layer.scale.one_level(true), one_cell = layer.scale.one_level(false);
  for (std::size_t i = 0; i < count; ++i) {
    const bool g = on_phase(i);
    // pattern_eta and global_phase_level_eta (pattern_frame.cpp) for the one direction used.
    const double even =
        g ? (major ? b.phase_eta_t[i] : b.phase_eta_s[i]) : (major ? b.eta_t[i] : b.eta_s[i]);
    const double reference = reference_of(i);
    const double nominal = nominal_rate(i);
    const double mapped_lambda = reads_mapped ? (major ? mapped.f2[i] : mapped.f1[i]) : 1;
    // Eq. 3, or Eq. 5 (pattern_eta); over a phase its nominal rate, times F where the phase
    // does not carry Eq. 5 itself; a phase that does, without a nominal rate: its measured rate
    // times F/F_ref.
    double eta = even * mapped_lambda;
    if (at_nominal_rate(i))
      eta = nominal;
    else if (g && nominal > 0)
      eta = nominal * mapped_lambda;
    else if (g && eigenvalue && reference > 0)
      eta = even * mapped_lambda / reference;
    global[i] = g;
    infinite[i] = std::isinf(eta);
    u[i] = g ? (major ? b.phase_major[i] : b.phase_minor[i]) : (major ? b.t[i] : b.s[i]);
    const FrequencyLevels l = g ? pattern_levels(eta, layer.scale.period_px, true, one_global)
                                : frequency_levels(eta, layer.scale.period_px, one_cell);
    rate[i] = g && even >= 0 ? even : l.eta;
    n0[i] = l.n0, n1[i] = l.n1, f[i] = l.f;
  }
  for (std::size_t i = count; i < kBatchLanes; ++i) {  // padding: sample 0 again, never read
    u[i] = u[0], rate[i] = rate[0], n0[i] = n0[0], n1[i] = n1[0], f[i] = f[0];
    global[i] = global[0], infinite[i] = infinite[0];
  }
  const double w = layer.line_width;
  const Lanes uu = load(u), r = load(rate), weight = load(f);
  const LaneMask is_global = load_mask(global);
  const auto level = [&](const Lanes& n) {
    const Lanes un = uu * n;
    return box_filtered_square_wave(select(is_global, un + 0.5 * w, un), r * n * b.footprint, w);
  };
  const Lanes coverage = select(load_mask(infinite), Lanes(w),
                                (1 - weight) * level(load(n0)) + weight * level(load(n1)));
  LaneColors color;
  pattern_colors(layer.color, b, color);
  // over(opaque(color, coverage), background)
  const Lanes k = 1.0 - coverage;
  store(load(color.r) * coverage + k * layer.background.r, out.r);
  store(load(color.g) * coverage + k * layer.background.g, out.g);
  store(load(color.b) * coverage + k * layer.background.b, out.b);
  store(coverage + k * layer.background.a, out.a);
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
