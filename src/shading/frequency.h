// frequency.h — how many pattern periods a cell gets, from the pixel footprint of (s, t).
//
// With η the per-pixel derivative of a texture coordinate u (Eq. 3, or Eq. 5 scaled by a
// mapped eigenvalue) and a target period P in pixels, 2^m periods per unit of u give P on
// screen, m = −log2(η·P). Eq. 4 evaluates the pattern at the two neighbouring whole levels
// m0 = ⌊m⌋ and m0 + 1 and blends them by f = m − m0, so periods stay within [P/2, 2P] and
// change without popping when η changes (zoom, poster size, cell size). Both levels have a
// whole number of periods per unit of u, so patterns meet the cell's sides in phase.
//
// Example: η = 1/200 (a cell 200 px across), P = 8 → m = 4.64: 16 and 32 periods, f = 0.64.
#pragma once

#include "field/invariants.h"
#include "shading/shading_point.h"

namespace tl {

enum class FrequencyMode { kEven, kEigenvalue };  // Eq. 3 | Eq. 5

// How big a pattern is on screen, shared by every pattern kind:
//   period_px  "period_px"  (per kind)        target period on screen, pixels; or "period_mm"
//                                            on paper, at the film's dpi (a print scene's
//                                            --size preview keeps the paper size: the same
//                                            stripes), or "period_domain", a fraction of the
//                                            domain's width (the same stripes at any size)
//   frequency  "frequency"  "even"            even: η of Eq. 3; eigenvalue: η of Eq. 5
//   mapping    "mapping"    {a:1, sigma:0.8}  F(λ) = a + σ·tanh(λ) of Eq. 2 (eigenvalue only)
//   levels     "levels"     "auto"            blend: Eq. 4, the two neighbouring levels mixed by
//                                            f (periods change smoothly with η); one: the
//                                            nearest level alone, mixed only within 1/20 of an
//                                            octave of the half-way point (no half-contrast
//                                            ghost stripes; a zoom still never pops); auto:
//                                            one over the global phases (their level is the
//                                            same in the whole of a still), blend over the
//                                            cell's (s, t) (the paper's: η differs per cell)
enum class LevelChoice { kAuto, kOne, kBlend };

struct PatternScale {
  double period_px = 8;
  FrequencyMode frequency = FrequencyMode::kEven;
  EigenvalueMapping mapping;
  double period_domain = 0;  // > 0: period_px is set from it for the film (set_film_scale)
  LevelChoice levels = LevelChoice::kAuto;

  // Whether patterns over global phases (global) or the cell's (s, t) draw one level.
  bool one_level(bool global) const {
    return levels == LevelChoice::kOne || (levels == LevelChoice::kAuto && global);
  }
};

struct FrequencyLevels {
  double n0 = 1, n1 = 2;  // periods per unit of u at levels m0 and m0 + 1
  double f = 0;           // weight of n1
  double eta = 0;         // the per-pixel derivative the levels were chosen for (≥ 0, finite)
};

// `eta` NaN, negative, zero or infinite gives one period per unit (a degenerate Jacobian).
// `one`: the nearest level alone ("levels": "one"), f 0 or 1 except within 1/20 octave of the
// half-way point between two, where it runs from one to the other.
FrequencyLevels frequency_levels(double eta, double period_px, bool one = false);

// η_s and η_t of a shading point for a pattern: Eq. 3, or Eq. 5 with F(λ1) on s and F(λ2) on
// t (the mapped eigenvalues of the mapping).
Eta pattern_eta(const ShadingPoint& p, const PatternScale& scale);
// The same for other per-pixel derivatives of p (the global phases'), through p's memo.
Eta pattern_eta(const ShadingPoint& p, const SurfaceDerivatives& d, const PatternScale& scale);

// pattern_frequency(d) (Eq. 3) for derivatives of p (its per_pixel or phase_per_pixel), once
// per sample: later calls with the same derivatives read p's memo.
Eta memo_frequency(const ShadingPoint& p, const SurfaceDerivatives& d);
// The mapped eigenvalues F(λ1), F(λ2) of p (Eq. 2), tanh computed once per sample and λ_ref.
double memo_mapped(const ShadingPoint& p, const EigenvalueMapping& m, bool major);

// Evaluates `pattern(ns, nt)` (periods per unit of s and t) at the four level combinations and
// blends them bilinearly (Eq. 4 in both directions). R is a value type with + and scalar *.
template <typename R, typename Pattern>
R blend_levels(const FrequencyLevels& ls, const FrequencyLevels& lt, Pattern pattern) {
  const R a = pattern(ls.n0, lt.n0), b = pattern(ls.n1, lt.n0);
  const R c = pattern(ls.n0, lt.n1), d = pattern(ls.n1, lt.n1);
  return (1 - lt.f) * ((1 - ls.f) * a + ls.f * b) + lt.f * ((1 - ls.f) * c + ls.f * d);
}

}  // namespace tl
