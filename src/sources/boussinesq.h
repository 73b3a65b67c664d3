// boussinesq.h — the closed-form stress of a point load on an elastic half-space.
//
// Frame of the half-space: the load P acts at the origin on the surface, (x, y) along the
// surface, `depth` > 0 into the body. Sign conventions: tension positive, so a load P > 0
// pushing into the body gives compressive (negative) normal stresses; ν is Poisson's ratio.
// With ρ² = x² + y² + z² (z = depth):
//   σxx = −P/(2πρ²)·[3z·x²/ρ³ − (1−2ν)·(z/ρ − ρ/(ρ+z) + x²(2ρ+z)/(ρ(ρ+z)²))]
//   σyy = the same with x ↔ y
//   σzz = −3P·z³/(2πρ⁵)
//   τxy = −P/(2πρ²)·[3xyz/ρ³ − (1−2ν)·xy(2ρ+z)/(ρ(ρ+z)²)]
//   τxz = −3P·x·z²/(2πρ⁵),  τyz = −3P·y·z²/(2πρ⁵)
// (Timoshenko & Goodier §138, in Cartesian form; see shared/reference/NOTES.md.) The field is
// singular at the load point (ρ = 0): callers keep away from it (see CubeLoadCase).
//
// The displacement field is given too, as an independent route for tests: with shear modulus G,
//   ux = P/(4πG)·[x·z/ρ³ − (1−2ν)·x/(ρ(ρ+z))],  uy likewise,
//   uz = P/(4πG)·[z²/ρ³ + 2(1−ν)/ρ]              (uz positive into the body).
#pragma once

#include "field/vec.h"

namespace tl {

// Symmetric 3×3 stress in Voigt-like named components.
struct Stress3 {
  double xx = 0, yy = 0, zz = 0, xy = 0, xz = 0, yz = 0;
};

inline Stress3 operator+(const Stress3& a, const Stress3& b) {
  return {a.xx + b.xx, a.yy + b.yy, a.zz + b.zz, a.xy + b.xy, a.xz + b.xz, a.yz + b.yz};
}

// Stress at (x, y, depth) in the half-space frame; depth must be > 0.
Stress3 boussinesq_stress(double load, double poisson, double x, double y, double depth);

// Displacement at (x, y, depth) in the half-space frame (z component positive into the body).
Vec3 boussinesq_displacement(double load, double poisson, double shear_modulus, double x, double y,
                             double depth);

}  // namespace tl
