// ellipsoid.h — an analytic ellipsoid glyph and its exact ray intersection (§5.1, Fig. 5).
//
// An ellipsoid is a centre, three orthonormal axes and a radius along each. A ray is
// intersected in the ellipsoid's unit-sphere space, o′ = D⁻¹Rᵀ(o − c), d′ = D⁻¹Rᵀd, without
// renormalizing d′, so the root t is the world ray parameter; the quadratic is solved in the
// cancellation-free form (q = −½(b + sign(b)√Δ), t = q/a, c/q). The normal is
// R·D⁻²·Rᵀ·(p − c), normalized. Bounds: the half-extent along world axis i is
// ‖(row i of R)·D‖ = √Σ_k (R_ik r_k)².
//
// Example: radii (2, 1, 0.5) at the origin, axes = world axes, a ray from (0, 0, 5) along −z
// meets it at t = 4.5 with normal (0, 0, 1).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "field/tensor2.h"
#include "field/vec.h"

namespace tl {

inline constexpr uint32_t kNoGlyphCell = 0xFFFFFFFFu;

struct Ellipsoid {
  Vec3 centre;
  Vec3 axis[3];       // orthonormal
  double radius[3];   // > 0
  uint32_t cell = 0;  // the cell it stands for (barycentroid glyphs), else kNoGlyphCell
  SymTensor2 tensor;  // the tensor it shows
  // 0: the ellipsoid; > 0: the superquadric of superquadric.h with this in-plane exponent α
  // (its axes and radii as above).
  double superquadric_alpha = 0;
};

struct EllipsoidHit {
  double t = 0;
  Vec3 normal;  // unit, facing the outside
};

// What the intersection asks of a glyph that does not change from ray to ray, computed once per
// glyph by the renderer (`intersect(Ellipsoid)` builds it per call: the same values, so the
// same bits either way). `glyph` is the ellipsoid it was made from.
struct EllipsoidFrame {
  const Ellipsoid* glyph = nullptr;
  double inv_radius[3] = {};  // 1 / radius, one division per axis and glyph
  // When set, a hit whose (x, y) lies outside this region (the even-odd rule over its edges:
  // a cell's outer loop and holes) is a miss — a glyph cut at its cell's sides (fit "clip").
  // Only the nearest hit is tested: exact for views straight down, as figures are.
  const std::vector<std::array<Vec2, 2>>* clip = nullptr;
};

// Whether (x, y) of `p` lies inside the frame's clip region (always, without one).
bool inside_clip(const EllipsoidFrame& f, Vec3 p);
EllipsoidFrame frame_of(const Ellipsoid& e);

// The nearest intersection with t in (t_min, t_max), if any (a superquadric glyph is passed on
// to superquadric.h).
bool intersect(const EllipsoidFrame& f, Vec3 origin, Vec3 direction, double t_min, double t_max,
               EllipsoidHit& hit);
bool intersect(const Ellipsoid& e, Vec3 origin, Vec3 direction, double t_min, double t_max,
               EllipsoidHit& hit);

// Axis-aligned bounds: centre ± half_extent (a superquadric's: those of its box).
Vec3 half_extent(const Ellipsoid& e);

}  // namespace tl
