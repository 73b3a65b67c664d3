// cantilever.h — the bending field: a cantilever beam under an end load, in closed form.
//
// The beam [0, L] × [−h/2, h/2] (unit thickness, I = h³/12) is clamped at x = 0 and carries a
// load P at its free end x = L, taken as a parabolic shear traction. Its elasticity solution is
// exact (Timoshenko & Goodier, Theory of Elasticity, §21):
//   σxx = P (L − x) y / I,   τxy = −P (h²/4 − y²) / (2 I),   σyy = 0.
// Tension above the neutral axis y = 0, compression below, pure shear on it: the field whose
// eigenvalues change character across a cell (issue 31), and one the Boussinesq loads lack.
// The principal directions are at 45° on the neutral axis and along the beam at its faces.
//
// Worked example: L = 10, h = 1, P = 1 → I = 1/12; at (0, 0.5): σxx = 60, τxy = 0 (uniaxial
// tension 60); at (5, 0): σxx = 0, τxy = −1.5 (pure shear, λ = ±1.5 at ±45°).
#pragma once

#include "field/tensor2.h"
#include "field/tensor_field.h"
#include "field/vec.h"

namespace tl {

struct Cantilever {
  double length = 10;  // L
  double depth = 1;    // h
  double load = 1;     // P

  double inertia() const { return depth * depth * depth / 12; }
  SymTensor2 stress_at(Vec2 p) const;
};

// The beam sampled on an nx × ny grid of vertices (two triangles per grid square); throws
// InputError for fewer than 2 or more than 16385 vertices a side.
TensorField2 sample_cantilever(const Cantilever& beam, int nx, int ny);

}  // namespace tl
