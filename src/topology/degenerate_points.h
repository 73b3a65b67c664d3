// degenerate_points.h — where the tensor is isotropic (λ1 = λ2), what kind of point it is,
// and which directions its separatrices leave in.
//
// In each triangle α = (T11 − T22)/2 and β = T12 are linear, so α = β = 0 at most once
// (barycentric solve of a 2×2 system). With a = ∂α/∂x, b = ∂α/∂y, c = ∂β/∂x, d = ∂β/∂y and
// δ = ad − bc: δ > 0 wedge (index +½), δ < 0 trisector (index −½), |δ| tiny: unstable.
// Near the point α(θ) = a cos θ + b sin θ, β(θ) = c cos θ + d sin θ along a ray θ; the ray is
// tangent to an eigenvector field exactly where g(θ) = β(θ)·cos 2θ − α(θ)·sin 2θ = 0, and it
// belongs to the major field when α(θ)·cos 2θ + β(θ)·sin 2θ > 0 (else the minor one; the
// opposite ray θ + π to the other field). Such a ray bounds sectors — a separatrix — when
// k(θ) = δ / (2(α(θ)² + β(θ)²)) − 1 < 0, and lies inside a parabolic sector when k > 0.
//   trisector: 3 roots in [0, π) → 3 major and 3 minor separatrices;
//   wedge:     1 root → 1 major, 1 minor separatrix; 3 roots → per field 2 separatrices and
//              1 parabolic ray.
//
// Worked example: α = x, β = y → δ = 1, a wedge; g(θ) = −sin θ, so θ = 0 (major) and θ = π
// (minor), both separatrices (k = −½).
//
// Points on a shared edge or vertex are found by several triangles and merged (within 1e-3
// of the mesh's mean edge length); they are classified by the area-weighted mean of those
// triangles' gradients (a, b, c, d), so that the split of the mesh around them does not turn
// their rays (a point on a grid line between two mirror-image triangles keeps its mirror
// symmetry); `triangle` is the lowest-numbered of them. Triangles or
// edges where α = β = 0 at all their vertices are degenerate elements of higher dimension:
// they are reported as such, and no point is made up inside them.
#pragma once

#include <cstdint>
#include <vector>

#include "field/tensor_field.h"
#include "topology/eigen_field.h"

namespace tl {

// kCentre, kCancelled and kHigherOrder are structures: clusters of points merged and classified
// by their index (degenerate_clusters.h).
enum class DegenerateType { kWedge, kTrisector, kUnstable, kCentre, kCancelled, kHigherOrder };
inline const char* to_string(DegenerateType t) {
  switch (t) {
    case DegenerateType::kWedge:
      return "wedge";
    case DegenerateType::kTrisector:
      return "trisector";
    case DegenerateType::kUnstable:
      return "unstable";
    case DegenerateType::kCentre:
      return "centre";
    case DegenerateType::kCancelled:
      return "cancelled";
    case DegenerateType::kHigherOrder:
      return "higher_order";
  }
  return "?";
}

struct DegenerateRay {
  double angle = 0;  // radians in [0, 2π)
  EigenField field = EigenField::kMajor;
  bool separatrix = true;  // false: the ray lies inside a parabolic sector
  bool spoke = false;      // a centre's radial line (traced, but a refinement line, not topology)

  bool operator==(const DegenerateRay&) const = default;
};

struct DegeneratePoint {
  Vec2 position;
  uint32_t triangle = 0;  // the triangle that classified it
  DegenerateType type = DegenerateType::kUnstable;
  double delta = 0;  // ad − bc
  double a = 0, b = 0, c = 0, d = 0;
  std::vector<DegenerateRay> rays;  // sorted by angle
  // Twice the Poincaré index: +1 wedge, −1 trisector, +2 centre/node/spiral, 0 cancelled pair.
  int index2 = 0;
  double radius = 0;          // a merged structure's extent: lines snap to it within this
  std::vector<Vec2> members;  // the points merged into a structure (empty for a single point)

  bool operator==(const DegeneratePoint&) const = default;
};

// A triangle or an edge on which the tensor is isotropic everywhere.
struct DegenerateElement {
  enum class Kind { kEdge, kTriangle } kind = Kind::kTriangle;
  uint32_t triangle = 0;             // the triangle (for an edge: one triangle holding it)
  uint32_t vertices[3] = {0, 0, 0};  // two or three mesh vertices

  bool operator==(const DegenerateElement&) const = default;
};

struct DegenerateSearch {
  std::vector<DegeneratePoint> points;
  std::vector<DegenerateElement> elements;

  bool operator==(const DegenerateSearch&) const = default;
};

struct DegenerateParams {
  // |δ| below this (relative to (|a|+|b|+|c|+|d|)²) is reported as kUnstable.
  double unstable_delta = 1e-9;
};

DegenerateSearch find_degenerate_points(const TensorField2& field,
                                        const DegenerateParams& params = {});

// Classification and rays from the four partial derivatives (exposed for tests and for
// closed-form fields).
DegeneratePoint classify_degenerate_point(Vec2 position, double a, double b, double c, double d,
                                          const DegenerateParams& params = {});

}  // namespace tl
