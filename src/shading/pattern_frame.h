// pattern_frame.h — the two coordinates a pattern runs over at a shading point, and their
// per-pixel derivatives, shared by the stripe, weave, knit and shear layers.
//
//   parameter    JSON key       default   meaning
//   coordinates  "coordinates"  "global"  global: the scene's global stripe phases
//                                         (phase/stripe_phase.h), u the minor field's stripes,
//                                         v the major field's, continuous across every cell
//                                         side; cell: the cell's own (s, t), as the paper does
//                                         (seams at hanging nodes, kept for its look)
//
// Global phases are centred: a pattern puts the middle of a line or thread on whole numbers of
// u and v, so it is even in each (the phase flips sign along the cut from a degenerate point)
// and periodic (it jumps by whole periods along the cut from a fork); its levels are whole
// multiples n ≥ 1 of the phase's base frequency. A point the scene has no phase for (a layer
// alone asks for it, or the hit lies off the field's mesh) falls back to the cell's (s, t).
//
//   const PatternFrame f = pattern_frame(p, layer.coordinates, layer.scale);
//   const FrequencyLevels lv = frame_levels(f, false, layer.scale);
//   coverage(f.uv.y * lv.n0 + f.centre, ...);
#pragma once

#include "core/json_reader.h"
#include "shading/frequency.h"
#include "shading/shading_point.h"

namespace tl {

enum class PatternCoordinates { kCell, kGlobal };

struct PatternFrame {
  Vec2 uv;  // (s, t) or (minor phase, major phase) in periods
  Eta eta;  // their per-pixel derivatives (Eq. 3, or Eq. 5 with the scale's mapping)
  // What Eq. 4's levels are chosen from: eta over the cell's (s, t); over a global phase its
  // nominal advance per pixel (global_phase_level_eta), so that a still draws one level.
  Eta level_eta;
  bool global = false;
  double centre = 0;  // what to add to u·n so that fract = ½ lies on whole numbers: ½ if global
};

PatternFrame pattern_frame(const ShadingPoint& p, PatternCoordinates coordinates,
                           const PatternScale& scale);

// η of the global phases at p for a pattern of `scale`: Eq. 3 from their derivatives, or
// Eq. 5. A phase solved with Eq. 5's frequency scale already draws the eigenvalues in its
// spacing; its levels are then chosen for the base frequency (its η times F/F_ref, see
// ShadingPoint::phase_reference), so the spacing changes on screen instead of being evened out
// by Eq. 4.
Eta global_phase_eta(const ShadingPoint& p, const PatternScale& scale);

// The η Eq. 4's levels are chosen from over the global phases: the phase's base frequency times
// the pixel's world size (ShadingPoint::phase_rate), not the phase's measured derivative, which
// wanders by tens of percent about it (at forks, where the spacing is solved to change) and
// would pick another level there; with Eq. 5 as global_phase_eta has it. Where a phase has no
// base frequency (a point built by hand), its measured η.
Eta global_phase_level_eta(const ShadingPoint& p, const PatternScale& scale);

// Eq. 4's levels for one direction of a frame: chosen from level_eta (one level or a blend, as
// the scale says), filtered at eta.
FrequencyLevels frame_levels(const PatternFrame& frame, bool s, const PatternScale& scale);

// Eq. 4's levels for a frame's η; over global phases no coarser than the base (n0 ≥ 1).
FrequencyLevels pattern_levels(double eta, double period_px, bool global, bool one = false);

// The levels of both directions of a lattice pattern (shear lines, knit): over global phases one
// level pair for both, from the geometric mean of their η, so the lattice is square on screen
// where the two phases advance alike (the blend mixes only (n, n) and (2n, 2n), never a 2:1
// lattice whose diagonals would tilt to 27° or 63°); over the cell's (s, t) each its own (the
// paper's: square only where the cell's map is).
struct LatticeLevels {
  FrequencyLevels s, t;
};
LatticeLevels lattice_levels(const PatternFrame& frame, const PatternScale& scale);

// "coordinates": "global" | "cell".
void read_pattern_coordinates(JsonReader& r, PatternCoordinates& coordinates);

}  // namespace tl
