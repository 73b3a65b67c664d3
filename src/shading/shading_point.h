// shading_point.h — what a layer knows about the surface at one sample: the cell it lies in,
// its texture coordinates, the field's tensor there and the image-space derivatives of (s, t).
#pragma once

#include <cstdint>

#include "cells/cell_geometry.h"
#include "field/eigen2.h"
#include "field/invariants.h"
#include "field/tensor2.h"
#include "shading/surface_derivatives.h"

namespace tl {

// What several layers ask of the same sample, computed on first use and kept with the inputs it
// was computed from, so a lookup compares those inputs and is never stale (frequency.h's
// memo_frequency and memo_mapped read it). Per sample, single-threaded: no synchronisation.
struct ShadingMemo {
  struct Rate {
    SurfaceDerivatives of;
    Eta eta;
  };
  Rate rates[2];  // the two sets of derivatives a sample has: the cell's (s, t), the phases'
  int rate_count = 0;
  double tanh_ref = 0, tanh_lambda1 = 0, tanh_lambda2 = 0;  // the key: λ_ref and the λ
  double tanh1 = 0, tanh2 = 0;                              // tanh(λ/λ_ref)
  bool has_tanh = false;
};

struct ShadingPoint {
  Vec2 position;  // in the domain plane (world z = 0)
  uint32_t cell = 0;
  CellClass cls = CellClass::kOther;
  Parameterization parameterization = Parameterization::kNone;
  Vec2 st;
  SymTensor2 tensor;
  Eigen2 eigen;
  Invariants invariants;
  // d(s,t)/d(pixel) for one whole pixel (the frequency of patterns follows these), and the
  // fraction of a pixel one sample stands for (patterns are filtered over that footprint).
  SurfaceDerivatives per_pixel;
  double footprint = 1.0;
  double pixel_world = 0;  // world length of one pixel at the hit (|dp/dx| for a whole pixel)
  // The global stripe phases of the scene (phase/stripe_phase.h) in periods of their base
  // frequency — x of the minor field's stripes, y of the major field's, so that they stand where
  // (s, t) stand — and their derivatives per pixel (ds_* of x, dt_* of y). has_phase says which
  // the scene solved (x, y).
  bool has_phase[2] = {false, false};
  // Solved with Eq. 5's frequency scale (x, y): the mapped eigenvalue F at which the phase runs
  // at its base frequency (its frequency is ν·reference/F); 0: not scaled.
  double phase_reference[2] = {0, 0};
  // The phases' base frequencies in periods per world unit (1 / the period solved for, x and
  // y): their nominal advance per pixel is pixel_world times it, the same wherever the camera
  // sees the domain alike — what Eq. 4's levels are chosen from (pattern_frame.h).
  double phase_rate[2] = {0, 0};
  Vec2 phase;
  SurfaceDerivatives phase_per_pixel;
  mutable ShadingMemo memo;
};

}  // namespace tl
