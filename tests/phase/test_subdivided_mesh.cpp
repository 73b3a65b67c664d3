// The phase mesh cut finer than the field's (phase/subdivided_mesh.h), against what a regular
// subdivision must be: k² triangles of a k-th of the sides tiling each triangle, sharing their
// vertices across the field's edges, tensors exactly those of the field's linear interpolation;
// and a phase solved on it carrying a period the field's own mesh cannot.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <set>

#include "common/grid_field.h"
#include "field/geometry2.h"
#include "phase/stripe_phase.h"
#include "phase/subdivided_mesh.h"

namespace tl {
namespace {

// A tensor field linear in x and y: what the field's triangles interpolate exactly.
SymTensor2 linear_tensor(Vec2 p) {
  return {1 + 2 * p.x, 0.5 * p.y, 3 - p.x + p.y};
}

double signed_area(const TriMesh2& m, const std::array<uint32_t, 3>& t) {
  return 0.5 * cross(m.points[t[1]] - m.points[t[0]], m.points[t[2]] - m.points[t[0]]);
}

// The edges of `m` used by one triangle, its boundary; −1 if an edge is used by more than two
// (not a conforming mesh: an inner edge used once also shows, as a boundary too long).
int boundary_edges_if_conforming(const TriMesh2& m) {
  std::map<std::pair<uint32_t, uint32_t>, int> uses;
  for (const auto& t : m.triangles)
    for (int c = 0; c < 3; ++c) {
      const uint32_t a = t[c], b = t[(c + 1) % 3];
      ++uses[{std::min(a, b), std::max(a, b)}];
    }
  int boundary = 0;
  for (const auto& [edge, n] : uses) {
    if (n > 2) return -1;
    boundary += n == 1;
  }
  return boundary;
}

TEST(SubdividedMesh, CutsEveryTriangleIntoKSquaredThatTileIt) {
  const TensorField2 f = testing::grid_field(4, {0, 0}, {1, 1}, linear_tensor);
  std::vector<double> values(f.mesh.points.size());
  for (std::size_t v = 0; v < values.size(); ++v) values[v] = 5 * f.mesh.points[v].x;
  for (int k : {1, 2, 3, 5}) {
    const SubdividedField s = subdivide_field(f, k, values);
    const TriMesh2& m = s.field.mesh;
    const auto kk = static_cast<std::size_t>(k * k);
    ASSERT_EQ(m.triangles.size(), f.mesh.triangles.size() * kk);
    ASSERT_EQ(m.points.size(), subdivided_vertex_count(f.mesh, k));
    // Each field triangle's k² sub-triangles: counter-clockwise, a k²-th of its area each.
    for (std::size_t t = 0; t < f.mesh.triangles.size(); ++t) {
      const double parent = signed_area(f.mesh, f.mesh.triangles[t]);
      for (std::size_t l = 0; l < kk; ++l)
        EXPECT_NEAR(signed_area(m, m.triangles[t * kk + l]), parent / static_cast<double>(kk),
                    1e-12)
            << k;
    }
    // Conforming: every edge belongs to two triangles, or to one along the square's sides
    // (12 field edges there, k pieces each).
    EXPECT_EQ(boundary_edges_if_conforming(m), 12 * k);
    // The field's vertices keep their numbers; new vertices carry the field's interpolation.
    for (std::size_t v = 0; v < m.points.size(); ++v) {
      const SymTensor2 want = linear_tensor(m.points[v]);
      EXPECT_NEAR(s.field.tensors[v].xx, want.xx, 1e-12);
      EXPECT_NEAR(s.field.tensors[v].xy, want.xy, 1e-12);
      EXPECT_NEAR(s.field.tensors[v].yy, want.yy, 1e-12);
      EXPECT_NEAR(s.values[v], 5 * m.points[v].x, 1e-12);
      if (v < f.mesh.points.size()) {
        EXPECT_EQ(m.points[v], f.mesh.points[v]);
      }
    }
  }
}

// The edges are counted and numbered whatever the vertex numbering (a renumbered field's edges
// do not come in the grid's order): the count against a set of the edges, and the cut mesh
// conforming across every field edge (a wrong edge number leaves a sub-edge used once inside).
TEST(SubdividedMesh, RenumberedVerticesGiveTheSameCountAndAConformingMesh) {
  TensorField2 f = testing::grid_field(6, {0, 0}, {1, 1}, linear_tensor);
  const std::size_t n = f.mesh.points.size();
  std::vector<uint32_t> to(n);
  for (std::size_t v = 0; v < n; ++v)
    to[v] = static_cast<uint32_t>((v * 17 + 5) % n);  // 17 ⊥ 36: a permutation
  TensorField2 g = f;
  for (std::size_t v = 0; v < n; ++v) {
    g.mesh.points[to[v]] = f.mesh.points[v];
    g.tensors[to[v]] = f.tensors[v];
  }
  for (auto& t : g.mesh.triangles)
    for (uint32_t& v : t) v = to[v];
  std::set<std::pair<uint32_t, uint32_t>> edges;
  for (const auto& t : g.mesh.triangles)
    for (int c = 0; c < 3; ++c)
      edges.insert({std::min(t[c], t[(c + 1) % 3]), std::max(t[c], t[(c + 1) % 3])});
  for (int k : {2, 3, 4}) {
    const std::size_t kk = static_cast<std::size_t>(k);
    EXPECT_EQ(subdivided_vertex_count(g.mesh, k),
              n + edges.size() * (kk - 1) + g.mesh.triangles.size() * (kk - 1) * (kk - 2) / 2);
    // The square's sides: 20 field edges, k pieces each.
    EXPECT_EQ(boundary_edges_if_conforming(subdivide_field(g, k, {}).field.mesh), 4 * 5 * k);
  }
}

// locate_sub_triangle finds, from barycentric coordinates alone, the sub-triangle that
// subdivide_field made there, and the point's coordinates in it.
TEST(SubdividedMesh, LocateFindsTheSubTriangleHoldingThePoint) {
  TensorField2 f;
  f.mesh.points = {{0.2, 0.1}, {1.3, 0.4}, {0.5, 1.2}};
  f.mesh.triangles = {{0, 1, 2}};
  f.tensors.assign(3, SymTensor2{1, 0, 1});
  uint64_t state = 12345;
  const auto uniform = [&] {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(state >> 11) / 9007199254740992.0;
  };
  for (int k : {1, 2, 3, 7}) {
    const TriMesh2 m = subdivide_field(f, k).field.mesh;
    for (int n = 0; n < 2000; ++n) {
      double b1 = uniform(), b2 = uniform();
      if (b1 + b2 > 1) b1 = 1 - b1, b2 = 1 - b2;
      if (n < 4) b1 = n == 1 || n == 3 ? 1 : 0, b2 = n == 2 ? 1 : 0;  // the corners too
      if (n == 3) b1 = 0.5, b2 = 0.5;
      const std::array<double, 3> bary{1 - b1 - b2, b1, b2};
      const Vec2 want =
          bary[0] * f.mesh.points[0] + bary[1] * f.mesh.points[1] + bary[2] * f.mesh.points[2];
      const SubTriangle s = locate_sub_triangle(k, bary);
      ASSERT_LT(s.local, static_cast<uint32_t>(k * k));
      const auto& t = m.triangles[s.local];
      Vec2 got{0, 0};
      for (int c = 0; c < 3; ++c) {
        EXPECT_GE(s.bary[c], 0);
        got = got + s.bary[c] * m.points[t[c]];
        // The corners' lattice points are the sub-triangle's vertices.
        const Vec2 lattice = f.mesh.points[0] +
                             (s.corner[c][0] / double(k)) * (f.mesh.points[1] - f.mesh.points[0]) +
                             (s.corner[c][1] / double(k)) * (f.mesh.points[2] - f.mesh.points[0]);
        EXPECT_NEAR(lattice.x, m.points[t[c]].x, 1e-12);
        EXPECT_NEAR(lattice.y, m.points[t[c]].y, 1e-12);
      }
      EXPECT_NEAR(s.bary[0] + s.bary[1] + s.bary[2], 1, 1e-12);
      EXPECT_NEAR(got.x, want.x, 1e-12) << k << " " << n;
      EXPECT_NEAR(got.y, want.y, 1e-12) << k << " " << n;
    }
  }
}

// Straight stripes at 0.4 rad of a period of 0.1 on an 11² grid (mean edge 0.11: a period of
// under one edge, which the field's own triangles cannot carry): solved with each triangle cut
// 5 times (edges of 0.022, 4.4 to a period), sampled through the field's triangles, the
// phase's gradient is ±ν·n everywhere and the stripes run along the major direction.
TEST(SubdividedMesh, ASubdividedPhaseCarriesAPeriodTheFieldCannot) {
  const double angle = 0.4, c = std::cos(angle), s = std::sin(angle);
  const TensorField2 f = testing::grid_field(11, {0, 0}, {1, 1}, [&](Vec2) {
    return SymTensor2{2 * c * c + s * s, c * s, 2 * s * s + c * c};
  });
  StripePhaseParams params{EigenField::kMajor, 0.1};
  params.subdivision = 5;
  const StripePhase phase = solve_stripe_phase(f, params);
  EXPECT_EQ(phase.subdivision, 5);
  ASSERT_EQ(phase.corner_phase.size(), 25 * f.mesh.triangles.size());
  const double nu = 2 * std::numbers::pi / 0.1;
  for (uint32_t t = 0; t < f.mesh.triangles.size(); ++t)
    for (double b1 : {0.05, 0.3, 0.61})
      for (double b2 : {0.07, 0.25}) {
        const PhaseSample p = sample_phase(phase, f.mesh, t, {1 - b1 - b2, b1, b2});
        EXPECT_NEAR(std::abs(dot(p.gradient, Vec2{-s, c})), nu, 1e-6 * nu) << t;
        EXPECT_NEAR(dot(p.gradient, Vec2{c, s}), 0, 1e-6 * nu) << t;
      }
  // Continuous across the field's edges: two triangles sharing one give one phase there (up to
  // the line field's sign and whole periods, which the stripes do not see).
  const auto& t0 = f.mesh.triangles[0];
  for (uint32_t t = 1; t < f.mesh.triangles.size(); ++t) {
    const auto& t1 = f.mesh.triangles[t];
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        if (t0[a] == t1[(b + 1) % 3] && t0[(a + 1) % 3] == t1[b]) {
          // The midpoint of the shared edge from either side.
          std::array<double, 3> b0{}, bb{};
          b0[a] = b0[(a + 1) % 3] = 0.5;
          bb[b] = bb[(b + 1) % 3] = 0.5;
          const double p0 = sample_phase(phase, f.mesh, 0, b0).phase;
          const double p1 = sample_phase(phase, f.mesh, t, bb).phase;
          EXPECT_NEAR(std::cos(p0), std::cos(p1), 1e-9);
        }
  }
}

}  // namespace
}  // namespace tl
