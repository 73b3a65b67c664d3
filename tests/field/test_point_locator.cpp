// Point location and linear interpolation: exact for linear fields, "outside" reported cleanly.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "common/grid_field.h"
#include "core/check.h"
#include "field/point_locator.h"
#include "sources/plane_cut.h"

namespace tl {
namespace {

// A regular grid over [x0, x1] × [y0, y1] with a linear tensor field.
TensorField2 linear_field(int n, double x0, double x1, double y0, double y1) {
  return testing::grid_field(n, {x0, y0}, {x1, y1}, [](Vec2 p) {
    return SymTensor2{1 + 2 * p.x - p.y, 0.5 * p.x + 3 * p.y, -p.x + 0.25 * p.y - 2};
  });
}

// An L-shaped domain: the triangles of a unit-square grid less its upper-right quarter.
void remove_upper_right_quarter(TensorField2& f) {
  std::vector<std::array<uint32_t, 3>> kept;
  for (const auto& t : f.mesh.triangles) {
    const Vec2 c = (1.0 / 3) * (f.mesh.points[t[0]] + f.mesh.points[t[1]] + f.mesh.points[t[2]]);
    if (!(c.x > 0.5 && c.y > 0.5)) kept.push_back(t);
  }
  f.mesh.triangles = kept;
}

TEST(PointLocator, LinearFieldIsInterpolatedExactly) {
  const TensorField2 f = linear_field(17, -2, 3, -1, 1);
  const PointLocator locator(f.mesh);
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> ux(-2, 3), uy(-1, 1);
  for (int k = 0; k < 20000; ++k) {
    const Vec2 p{ux(rng), uy(rng)};
    const auto t = interpolate(f, locator, p);
    ASSERT_TRUE(t.has_value()) << p.x << " " << p.y;
    EXPECT_NEAR(t->xx, 1 + 2 * p.x - p.y, 1e-12);
    EXPECT_NEAR(t->xy, 0.5 * p.x + 3 * p.y, 1e-12);
    EXPECT_NEAR(t->yy, -p.x + 0.25 * p.y - 2, 1e-12);
  }
}

// Built on a mesh that then moves into another object (as the pipeline moves the field into the
// prepared scene), the locator follows it and answers as one built on the moved mesh; one
// asked to follow another mesh refuses.
TEST(PointLocator, FollowsItsMeshWhenTheMeshMoves) {
  TensorField2 f = linear_field(9, 0, 1, 0, 1);
  const TensorField2 copy = f;
  PointLocator locator(f.mesh);
  const TriMesh2 moved = std::move(f.mesh);
  locator.follow_move(moved);
  const PointLocator fresh(copy.mesh);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  for (int k = 0; k < 2000; ++k) {
    const Vec2 p{u(rng), u(rng)};
    const auto a = locator.locate(p), b = fresh.locate(p);
    ASSERT_TRUE(a && b);
    EXPECT_EQ(a->triangle, b->triangle);
    EXPECT_EQ(a->bary, b->bary);
  }
  const TensorField2 other = linear_field(5, 0, 1, 0, 1);
  EXPECT_THROW(locator.follow_move(other.mesh), InternalError);
}

TEST(PointLocator, BarycentricWeightsReproducePosition) {
  const TensorField2 f = linear_field(9, 0, 1, 0, 1);
  const PointLocator locator(f.mesh);
  const Vec2 p{0.3141, 0.2718};
  const auto hit = locator.locate(p);
  ASSERT_TRUE(hit);
  const auto& tri = f.mesh.triangles[hit->triangle];
  Vec2 q{0, 0};
  for (int i = 0; i < 3; ++i) q = q + hit->bary[i] * f.mesh.points[tri[i]];
  EXPECT_NEAR(q.x, p.x, 1e-15);
  EXPECT_NEAR(q.y, p.y, 1e-15);
}

// The hinted query is the same query: whatever the hint (none, the right triangle, a wrong
// one, a neighbour across the edge the point lies on, one a few triangles away that the walk
// starts from), the answer is locate()'s bit for bit.
TEST(PointLocator, HintNeverChangesTheAnswer) {
  const TensorField2 f = linear_field(13, -1, 1, -1, 1);
  const PointLocator locator(f.mesh);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1.2, 1.2);
  std::uniform_int_distribution<uint32_t> tri(0, static_cast<uint32_t>(f.mesh.triangles.size()));
  uint32_t running = UINT32_MAX;  // as the renderer uses it: the last answer
  int hits_kept = 0, walked = 0;
  for (int k = 0; k < 20000; ++k) {
    // Half the points on mesh edges and vertices (grid lines), where triangles share points.
    Vec2 p{u(rng), u(rng)};
    if (k % 2) p.x = std::round(p.x * 6) / 6;
    const auto plain = locator.locate(p);
    uint32_t random_hint = tri(rng);  // may be past the end: no hint
    const uint32_t before = running;
    for (uint32_t* hint : {&random_hint, &running}) {
      const auto hinted = locator.locate(p, *hint);
      ASSERT_EQ(hinted.has_value(), plain.has_value());
      if (!plain) continue;
      EXPECT_EQ(hinted->triangle, plain->triangle) << p.x << " " << p.y;
      EXPECT_EQ(hinted->bary, plain->bary) << p.x << " " << p.y;
      EXPECT_EQ(*hint, plain->triangle);
    }
    hits_kept += plain && running == before;
    // A hint near the answer (the triangle of a point up to three triangles away): the walk.
    const std::optional<PointLocation> near =
        locator.locate({p.x + 0.4 * u(rng), p.y + 0.4 * u(rng)});
    if (near) {
      uint32_t hint = near->triangle;
      const auto hinted = locator.locate(p, hint);
      ASSERT_EQ(hinted.has_value(), plain.has_value());
      if (plain) {
        EXPECT_EQ(hinted->triangle, plain->triangle) << p.x << " " << p.y;
        EXPECT_EQ(hinted->bary, plain->bary) << p.x << " " << p.y;
        EXPECT_EQ(hint, plain->triangle);
        walked += near->triangle != plain->triangle;
      }
    }
  }
  EXPECT_GT(hits_kept, 0);
  EXPECT_GT(walked, 1000);  // hints that were not the answer
}

TEST(PointLocator, OutsideAndNonFiniteAreReported) {
  const TensorField2 f = linear_field(5, 0, 1, 0, 1);
  const PointLocator locator(f.mesh);
  EXPECT_FALSE(locator.locate({-0.01, 0.5}));
  EXPECT_FALSE(locator.locate({0.5, 1.01}));
  EXPECT_FALSE(locator.locate({1e300, 0}));
  EXPECT_FALSE(locator.locate({NAN, 0.5}));
  // Boundary points, vertices and corners are inside.
  EXPECT_TRUE(locator.locate({0, 0}));
  EXPECT_TRUE(locator.locate({1, 1}));
  EXPECT_TRUE(locator.locate({0.5, 0}));
  EXPECT_TRUE(locator.locate({1, 0.3}));
}

TEST(PointLocator, NonConvexDomainHasHoles) {
  TensorField2 f = linear_field(9, 0, 1, 0, 1);
  remove_upper_right_quarter(f);
  const PointLocator locator(f.mesh);
  EXPECT_FALSE(locator.locate({0.75, 0.75}));
  EXPECT_TRUE(locator.locate({0.25, 0.75}));
  EXPECT_TRUE(locator.locate({0.75, 0.25}));
}

// The walk's steps, against their geometric meaning: the triangle across edge k of t is the one
// holding a point just beyond that edge's midpoint, and none on the domain's boundary (an
// L-shaped domain, so the boundary has an inner corner, with its vertices jittered).
TEST(PointLocator, AcrossEachEdgeIsTheTriangleBeyondIt) {
  TensorField2 f = linear_field(13, 0, 1, 0, 1);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> jitter(-0.02, 0.02);
  for (Vec2& q : f.mesh.points)
    if (q.x > 0 && q.x < 1 && q.y > 0 && q.y < 1) q = {q.x + jitter(rng), q.y + jitter(rng)};
  remove_upper_right_quarter(f);
  const PointLocator locator(f.mesh);
  int inner = 0, boundary = 0;
  for (uint32_t t = 0; t < f.mesh.triangles.size(); ++t)
    for (int k = 0; k < 3; ++k) {
      const auto& tri = f.mesh.triangles[t];
      const Vec2 a = f.mesh.points[tri[(k + 1) % 3]], b = f.mesh.points[tri[(k + 2) % 3]];
      const Vec2 e = b - a;
      const Vec2 outward = (1e-4 / std::sqrt(e.x * e.x + e.y * e.y)) * Vec2{e.y, -e.x};
      const auto beyond = locator.locate(0.5 * (a + b) + outward);  // counter-clockwise: right
      if (beyond) {
        ++inner;
        EXPECT_EQ(locator.across(t, k), beyond->triangle) << t << " " << k;
      } else {
        ++boundary;
        EXPECT_EQ(locator.across(t, k), UINT32_MAX) << t << " " << k;
      }
    }
  EXPECT_GT(inner, 500);
  EXPECT_GT(boundary, 40);
}

TEST(PointLocator, BinsScaleWithTheMesh) {
  // A large field: queries must still land (guards the bin arithmetic at the far edges).
  const TensorField2 f =
      sample_plane_cut(two_point_load(), parse_axis_plane("z=0.5", 1.0), 301, 301);
  const PointLocator locator(f.mesh);
  for (const Vec2& p : f.mesh.points) ASSERT_TRUE(locator.locate(p));
}

}  // namespace
}  // namespace tl
