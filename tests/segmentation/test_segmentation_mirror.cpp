// Symmetry as an oracle (issue 33, item 7), for the topology: degenerate points and separatrices.
// (The refinement's cells do not mirror yet: a split seed chosen between two mirror-image
// vertices that tie goes to the lower vertex number, and every later split follows; 108 of 296
// cells of the two-point load at 257² have no cell of their area around the image of their
// centroid under x → −x, 3 of 133 of the one-point load's under y → −y. That a mirrored field
// segments into the mirrored cells is SegmentationScale.MirroredFieldGivesTheMirroredSegmentation.)
// The two-point load
// (+P at x = −0.5, −P at +0.5) is antisymmetric under the mirror x → −x: σ(Mp) = −M σ(p) M with M =
// diag(−1, 1), so its major and minor eigenvector fields swap; it is symmetric under y → −y. The
// one-point load is symmetric under x → −x, y → −y and x ↔ y: σ(Mp) = M σ(p) M, nothing swaps. The
// built-in grids split their squares along alternating diagonals, a mesh with the same mirrors (for
// an even number of squares a side), so the segmentation must mirror as the field does — degenerate
// points with their types, separatrices (of the swapped field where it swaps) — within the tracer's
// tolerance.
//
// Found by these tests and fixed: a grid split along one diagonal everywhere (not mirror-
// symmetric: separatrices across the domain ended 3 mean edges from their images); duplicate
// separatrices kept by the order of their end points (the two-point load's left wedge pair kept
// its straight joining line, the right pair the two curves from its inner wedge); and an
// isotropic point of index +1 on a mesh vertex found once, as a wedge, by the one triangle that
// held it (the one-point load's centre: one spoke on a diagonal, none on its mirror).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "field/mesh_metrics.h"
#include "segmentation/segmentation.h"
#include "sources/builtin_field.h"

namespace tl {
namespace {

struct Mirror {
  const char* name;
  double m[2][2];  // p → M p
  bool swaps;      // the field maps to minus itself: major and minor swap
  Vec2 operator()(Vec2 p) const {
    return {m[0][0] * p.x + m[0][1] * p.y, m[1][0] * p.x + m[1][1] * p.y};
  }
};

constexpr Mirror kMirrorX{"x -> -x", {{-1, 0}, {0, 1}}, false};
constexpr Mirror kMirrorY{"y -> -y", {{1, 0}, {0, -1}}, false};
constexpr Mirror kDiagonal{"x <-> y", {{0, 1}, {1, 0}}, false};

// The largest distance from a point of `a` to the polyline `b` (one side of Hausdorff's).
double farthest_from(const std::vector<Vec2>& a, const std::vector<Vec2>& b) {
  double worst = 0;
  for (Vec2 p : a) {
    double best = b.size() == 1 ? length(p - b[0]) : INFINITY;
    for (std::size_t i = 0; i + 1 < b.size(); ++i) {
      const Vec2 d = b[i + 1] - b[i];
      const double len2 = dot(d, d);
      const double t = len2 > 0 ? std::clamp(dot(p - b[i], d) / len2, 0.0, 1.0) : 0.0;
      best = std::min(best, length(p - (b[i] + t * d)));
    }
    worst = std::max(worst, best);
  }
  return worst;
}

EigenField swapped(EigenField f, bool swaps) {
  if (!swaps) return f;
  return f == EigenField::kMajor ? EigenField::kMinor : EigenField::kMajor;
}

void expect_mirrored(const Segmentation& s, double h, const Mirror& mirror,
                     const std::string& what) {
  // Degenerate points: each has its image, of the same type.
  int unmatched_points = 0;
  for (const DegeneratePoint& p : s.degenerate.points) {
    bool found = false;
    for (const DegeneratePoint& q : s.degenerate.points)
      found |= q.type == p.type && length(q.position - mirror(p.position)) < 1e-6;
    unmatched_points += !found;
  }
  EXPECT_FALSE(s.degenerate.points.empty()) << what;
  EXPECT_EQ(unmatched_points, 0) << what << ", " << mirror.name << ": of "
                                 << s.degenerate.points.size() << " degenerate points";
  // Separatrices: each has an image of its own field, or of the other where the field swaps,
  // within half a mean edge.
  int unmatched = 0, separatrices = 0;
  double worst = 0;
  for (const SegLine& l : s.lines) {
    if (l.origin != LineOrigin::kSeparatrix) continue;
    ++separatrices;
    std::vector<Vec2> image = l.points;
    for (Vec2& p : image) p = mirror(p);
    double best = INFINITY;
    for (const SegLine& m : s.lines)
      if (m.origin == LineOrigin::kSeparatrix && m.field == swapped(l.field, mirror.swaps))
        best = std::min(best,
                        std::max(farthest_from(image, m.points), farthest_from(m.points, image)));
    worst = std::max(worst, best);
    unmatched += !(best < 0.5 * h);
  }
  EXPECT_EQ(unmatched, 0) << what << ", " << mirror.name << ": of " << separatrices
                          << " separatrices; the worst is " << worst / h
                          << " mean edges from its image";
}

Segmentation segment_builtin(const std::string& load, const std::string& resolution, double& h) {
  BuiltinField b;
  b.load = load;
  b.resolution = resolution;
  const TensorField2 f = make_builtin_field(b);
  h = mean_edge_length(f.mesh);
  return segment_field(f);
}

TEST(SegmentationMirror, TwoPointLoadMirrorsWithTheFieldsSwapped) {
  for (const std::string n : {"257", "513"}) {
    double h = 0;
    const Segmentation s = segment_builtin("two-point", n, h);
    const Mirror swap_x{"x -> -x", {{-1, 0}, {0, 1}}, true};
    for (const Mirror& m : {swap_x, kMirrorY}) expect_mirrored(s, h, m, "two-point " + n);
  }
}

TEST(SegmentationMirror, OnePointLoadMirrorsFourWays) {
  for (const std::string n : {"257", "513"}) {
    double h = 0;
    const Segmentation s = segment_builtin("one-point", n, h);
    for (const Mirror& m : {kMirrorX, kMirrorY, kDiagonal})
      expect_mirrored(s, h, m, "one-point " + n);
  }
}

}  // namespace
}  // namespace tl
