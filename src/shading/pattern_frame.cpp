#include "shading/pattern_frame.h"

#include <cmath>
#include <string>

namespace tl {

Eta global_phase_eta(const ShadingPoint& p, const PatternScale& scale) {
  Eta eta = pattern_eta(p, p.phase_per_pixel, scale);
  if (scale.frequency == FrequencyMode::kEigenvalue) {
    // pattern_eta multiplied by the mapped eigenvalue; a scaled phase carries it already (its
    // frequency is ν·F_ref/F, phase/phase_setup.h), so its levels are those of the unscaled
    // phase: the measured derivative times F/F_ref — the same level everywhere, and the
    // density varies with the phase itself.
    const Eta even = memo_frequency(p, p.phase_per_pixel);
    if (p.phase_reference[0] > 0)
      eta.s = even.s * memo_mapped(p, scale.mapping, true) / p.phase_reference[0];
    if (p.phase_reference[1] > 0)
      eta.t = even.t * memo_mapped(p, scale.mapping, false) / p.phase_reference[1];
  }
  return eta;
}

Eta global_phase_level_eta(const ShadingPoint& p, const PatternScale& scale) {
  Eta eta = global_phase_eta(p, scale);
  const auto nominal = [&](int k, bool major_scale, double& out) {
    if (!(p.phase_rate[k] > 0) || !(p.pixel_world > 0)) return;  // measured, as computed
    out = p.phase_rate[k] * p.pixel_world;
    // Eq. 5 through the levels where the phase does not carry it (pattern_eta's factor).
    if (scale.frequency == FrequencyMode::kEigenvalue && !(p.phase_reference[k] > 0))
      out *= memo_mapped(p, scale.mapping, major_scale);
  };
  nominal(0, true, eta.s);
  nominal(1, false, eta.t);
  return eta;
}

PatternFrame pattern_frame(const ShadingPoint& p, PatternCoordinates coordinates,
                           const PatternScale& scale) {
  PatternFrame f;
  if (coordinates == PatternCoordinates::kGlobal && p.has_phase[0] && p.has_phase[1]) {
    f.uv = p.phase;
    f.eta = global_phase_eta(p, scale);
    f.level_eta = global_phase_level_eta(p, scale);
    f.global = true;
    f.centre = 0.5;
    return f;
  }
  // One phase only (a stripe layer solves just its field's): that one is global, the other is
  // the cell's (a stripe layer reads only its own).
  f.uv = p.st;
  f.eta = f.level_eta = pattern_eta(p, scale);
  if (coordinates == PatternCoordinates::kGlobal && (p.has_phase[0] || p.has_phase[1])) {
    const Eta g = global_phase_eta(p, scale), level = global_phase_level_eta(p, scale);
    if (p.has_phase[0]) f.uv.x = p.phase.x, f.eta.s = g.s, f.level_eta.s = level.s;
    if (p.has_phase[1]) f.uv.y = p.phase.y, f.eta.t = g.t, f.level_eta.t = level.t;
    f.global = true;
    f.centre = 0.5;
  }
  return f;
}

FrequencyLevels pattern_levels(double eta, double period_px, bool global, bool one) {
  FrequencyLevels l = frequency_levels(eta, period_px, one);
  if (global && l.n0 < 1) l.n0 = 1, l.n1 = 2, l.f = 0;  // the base is the coarsest there is
  return l;
}

FrequencyLevels frame_levels(const PatternFrame& f, bool s, const PatternScale& scale) {
  FrequencyLevels l = pattern_levels(s ? f.level_eta.s : f.level_eta.t, scale.period_px, f.global,
                                     scale.one_level(f.global));
  if (l.eta > 0) l.eta = s ? f.eta.s : f.eta.t;  // filtered at the rate it really runs
  return l;
}

LatticeLevels lattice_levels(const PatternFrame& f, const PatternScale& scale) {
  if (!f.global) return {frame_levels(f, true, scale), frame_levels(f, false, scale)};
  const FrequencyLevels l = pattern_levels(std::sqrt(f.level_eta.s * f.level_eta.t),
                                           scale.period_px, true, scale.one_level(true));
  FrequencyLevels ls = l, lt = l;
  ls.eta = f.eta.s, lt.eta = f.eta.t;  // each direction's own footprint for filtering
  return {ls, lt};
}

void read_pattern_coordinates(JsonReader& r, PatternCoordinates& c) {
  std::string name = c == PatternCoordinates::kCell ? "cell" : "global";
  r.string("coordinates", name, {"global", "cell"});
  c = name == "cell" ? PatternCoordinates::kCell : PatternCoordinates::kGlobal;
}

}  // namespace tl
