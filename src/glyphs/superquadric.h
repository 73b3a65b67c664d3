// superquadric.h — superquadric tensor glyphs (Kindlmann 2004; Schultz & Kindlmann 2010, who
// extend them to indefinite tensors) for the in-plane stress tensor, ray-intersected by root
// finding on the implicit form (as teem's echo tracer does).
//
// In the glyph's own frame, radii divided out (x along the major eigenvector, y the minor, z the
// plane's normal), the surface is
//     f(x, y, z) = (|x|^(2/α) + |y|^(2/α))^α + z² = 1,
// horizontal sections are superellipses |x|^(2/α) + |y|^(2/α) = const, the vertical profile is
// round. The in-plane exponent α tells what an ellipse cannot:
//     anisotropy a = | |λ1| − |λ2| | / (|λ1| + |λ2|) ∈ [0, 1],
//     α = k · (1 − a)^γ, clamped to [0.1, 3],  k = 1 for a definite tensor (λ1·λ2 ≥ 0),
//                                              k = 3 for an indefinite one (tension and
//                                              compression at once),
// with γ the sharpness (default 3, Kindlmann's). A definite isotropic tensor is a disc-like
// ellipsoid (α = 1), a definite anisotropic one a bar with sharp edges (α → 0.1); pure shear
// (λ1 = −λ2) is an astroid whose four cusps point along the eigenvectors (α = 3), concave —
// a shape no definite tensor gets. At λ2 = 0 (a = 1) both rules give the same bar, so the
// shape changes continuously as a stress changes sign.
//
// Intersection: the ray, in the frame above, is clipped to the unit box (the surface lies in
// it for every α ≤ 3), sampled at 256 even steps for the first change of sign of f − 1, and
// the root bisected to double precision. A part of the glyph thinner than a step (0.014 of
// the box in the worst direction) can be missed; for a glyph 100 px across that is under a
// pixel. The normal is ∇f mapped back to the world.
//
// Example: radii (2, 1, 0.5) at the origin, α = 3 (pure shear), a ray down the z axis from
// (0, 0, 5) meets it at t = 4.5 (the top, (0, 0, 0.5)) with normal (0, 0, 1), as the ellipsoid.
#pragma once

#include "glyphs/ellipsoid.h"

namespace tl {

inline constexpr double kSuperquadricMinAlpha = 0.1, kSuperquadricMaxAlpha = 3;

// α for an in-plane tensor with eigenvalues λ1 ≥ λ2 and sharpness γ > 0.
double superquadric_alpha(double lambda1, double lambda2, double sharpness);

// f − 1 at a point of the glyph's frame (radii divided out): < 0 inside.
double superquadric_implicit(double x, double y, double z, double alpha);

bool intersect_superquadric(const Ellipsoid& glyph, Vec3 origin, Vec3 direction, double t_min,
                            double t_max, EllipsoidHit& hit);

// The in-plane section's gauge at (x, y) of the frame: the factor by which the section must be
// scaled to pass through the point ((|x|^(2/α) + |y|^(2/α))^(α/2)); 1 on the outline.
double superquadric_gauge(double x, double y, double alpha);

}  // namespace tl
