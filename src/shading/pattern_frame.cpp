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

PatternFrame pattern_frame(const ShadingPoint& p, PatternCoordinates coordinates,
                           const PatternScale& scale) {
  PatternFrame f;
  if (coordinates == PatternCoordinates::kGlobal && p.has_phase[0] && p.has_phase[1]) {
    f.uv = p.phase;
    f.eta = global_phase_eta(p, scale);
    f.global = true;
    f.centre = 0.5;
    return f;
  }
  // One phase only (a stripe layer solves just its field's): that one is global, the other is
  // the cell's (a stripe layer reads only its own).
  f.uv = p.st;
  f.eta = pattern_eta(p, scale);
  if (coordinates == PatternCoordinates::kGlobal && (p.has_phase[0] || p.has_phase[1])) {
    const Eta g = global_phase_eta(p, scale);
    if (p.has_phase[0]) f.uv.x = p.phase.x, f.eta.s = g.s;
    if (p.has_phase[1]) f.uv.y = p.phase.y, f.eta.t = g.t;
    f.global = true;
    f.centre = 0.5;
  }
  return f;
}

FrequencyLevels pattern_levels(double eta, double period_px, bool global) {
  FrequencyLevels l = frequency_levels(eta, period_px);
  if (global && l.n0 < 1) l.n0 = 1, l.n1 = 2, l.f = 0;  // the base is the coarsest there is
  return l;
}

LatticeLevels lattice_levels(const PatternFrame& f, double period_px) {
  if (!f.global)
    return {pattern_levels(f.eta.s, period_px, false), pattern_levels(f.eta.t, period_px, false)};
  const FrequencyLevels l = pattern_levels(std::sqrt(f.eta.s * f.eta.t), period_px, true);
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
