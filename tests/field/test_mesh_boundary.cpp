// Boundary loops (field/mesh_boundary.h) against hand-worked meshes — a grid's one
// counter-clockwise loop, an annulus's outer and inner loops, a bowtie pinched at one vertex —
// and against the plain definition on larger and shuffled meshes: a directed side is on the
// boundary when no triangle has its opposite, and loops start at the lowest unused side (the
// map-based version this one replaced, kept here as the oracle). And the mesh's edges
// (field/mesh_edges.h) against one sort of all sides.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <random>

#include "common/grid_field.h"
#include "field/geometry2.h"
#include "field/mesh_boundary.h"
#include "field/mesh_edges.h"

namespace tl {
namespace {

std::vector<BoundaryLoop> by_definition(const TriMesh2& mesh) {
  std::map<std::pair<uint32_t, uint32_t>, int> directed;
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) directed[{t[k], t[(k + 1) % 3]}] += 1;
  std::multimap<uint32_t, uint32_t> next;
  for (const auto& [e, count] : directed)
    if (!directed.count({e.second, e.first})) next.emplace(e.first, e.second);
  std::vector<BoundaryLoop> loops;
  while (!next.empty()) {
    const uint32_t start = next.begin()->first;
    BoundaryLoop loop;
    uint32_t prev = start, cur = next.begin()->second;
    next.erase(next.begin());
    loop.vertices.push_back(start);
    while (cur != start) {
      loop.vertices.push_back(cur);
      auto [lo, hi] = next.equal_range(cur);
      if (lo == hi) break;
      auto pick = lo;
      if (std::next(lo) != hi) {
        const Vec2 in = mesh.points[cur] - mesh.points[prev];
        double best = 1e300;
        for (auto it = lo; it != hi; ++it) {
          const Vec2 out = mesh.points[it->second] - mesh.points[cur];
          const double angle = std::atan2(cross(in, out), dot(in, out));
          if (angle < best) best = angle, pick = it;
        }
      }
      prev = cur, cur = pick->second;
      next.erase(pick);
    }
    std::vector<Vec2> points;
    for (uint32_t v : loop.vertices) points.push_back(mesh.points[v]);
    loop.outer = signed_area(points) > 0;
    loops.push_back(std::move(loop));
  }
  return loops;
}

void expect_same_loops(const TriMesh2& mesh) {
  const std::vector<BoundaryLoop> got = boundary_loops(mesh), want = by_definition(mesh);
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].vertices, want[i].vertices) << "loop " << i;
    EXPECT_EQ(got[i].outer, want[i].outer) << "loop " << i;
  }
}

// The mesh's vertices renumbered at random (the triangles keep their corners' order).
TriMesh2 renumbered(const TriMesh2& m, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<uint32_t> perm(m.points.size());
  std::iota(perm.begin(), perm.end(), 0u);
  std::shuffle(perm.begin(), perm.end(), rng);
  TriMesh2 out;
  out.points.resize(m.points.size());
  for (std::size_t v = 0; v < perm.size(); ++v) out.points[perm[v]] = m.points[v];
  for (auto t : m.triangles) out.triangles.push_back({perm[t[0]], perm[t[1]], perm[t[2]]});
  return out;
}

TriMesh2 grid(int n) {
  return testing::grid_field(n, {0, 0}, {1, 1}, [](Vec2) { return SymTensor2{1, 0, 0}; }).mesh;
}

TEST(MeshBoundary, GridHasOneCounterClockwiseLoopOfItsSideVertices) {
  const TriMesh2 m = grid(3);  // vertices 0..8, row by row
  const std::vector<BoundaryLoop> loops = boundary_loops(m);
  ASSERT_EQ(loops.size(), 1u);
  EXPECT_TRUE(loops[0].outer);
  EXPECT_EQ(loops[0].vertices, (std::vector<uint32_t>{0, 1, 2, 5, 8, 7, 6, 3}));
  expect_same_loops(grid(17));
}

TEST(MeshBoundary, AnnulusHasAnOuterAndAClockwiseInnerLoop) {
  TriMesh2 m = grid(4);  // 3×3 squares; the middle one removed
  const std::size_t before = m.triangles.size();
  std::erase_if(m.triangles, [&](const std::array<uint32_t, 3>& t) {
    return std::all_of(t.begin(), t.end(),
                       [](uint32_t v) { return v == 5 || v == 6 || v == 9 || v == 10; });
  });
  ASSERT_EQ(m.triangles.size(), before - 2);
  const std::vector<BoundaryLoop> loops = boundary_loops(m);
  ASSERT_EQ(loops.size(), 2u);
  EXPECT_TRUE(loops[0].outer);
  EXPECT_EQ(loops[0].vertices.size(), 12u);
  EXPECT_FALSE(loops[1].outer);
  std::vector<uint32_t> inner = loops[1].vertices;
  std::sort(inner.begin(), inner.end());
  EXPECT_EQ(inner, (std::vector<uint32_t>{5, 6, 9, 10}));
  expect_same_loops(m);
}

// Two triangles touching at vertex 1: arriving along 0 → 1, the side turning most to the right
// is 1 → 3, onto the other triangle, so the one loop passes the pinch twice (a figure eight,
// each piece counter-clockwise) — what the header's rule gives, worked by hand.
TEST(MeshBoundary, BowtiePinchedAtOneVertexIsOneLoopThroughThePinchTwice) {
  TriMesh2 m;
  m.points = {{-1, -1}, {0, 0}, {-1, 1}, {1, -1}, {1, 1}};
  m.triangles = {{0, 1, 2}, {1, 3, 4}};
  const std::vector<BoundaryLoop> loops = boundary_loops(m);
  ASSERT_EQ(loops.size(), 1u);
  EXPECT_EQ(loops[0].vertices, (std::vector<uint32_t>{0, 1, 3, 4, 1, 2}));
  EXPECT_TRUE(loops[0].outer);
  expect_same_loops(m);
}

TEST(MeshBoundary, ShuffledVerticesAndTrianglesGiveTheDefinitionsLoops) {
  TriMesh2 shuffled = renumbered(grid(33), 7);
  std::mt19937 rng(8);
  std::shuffle(shuffled.triangles.begin(), shuffled.triangles.end(), rng);
  expect_same_loops(shuffled);
  const std::vector<BoundaryLoop> loops = boundary_loops(shuffled);
  ASSERT_EQ(loops.size(), 1u);
  EXPECT_EQ(loops[0].vertices.size(), 4u * 32);
}

TEST(MeshEdges, EachEdgeOnceInTheOrderOfOneSortOfAllSides) {
  const TriMesh2 m = renumbered(grid(9), 3);
  std::vector<std::array<uint32_t, 2>> want;
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k)
      want.push_back({std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3])});
  std::sort(want.begin(), want.end());
  want.erase(std::unique(want.begin(), want.end()), want.end());
  EXPECT_EQ(mesh_edges(m), want);
  EXPECT_EQ(want.size(), 2u * 8 * 9 + 8u * 8);  // 144 grid edges and 64 diagonals
}

}  // namespace
}  // namespace tl
