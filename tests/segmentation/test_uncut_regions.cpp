// Vertex regions that no line cuts (uncut_regions.h): the worked example of its header, and the
// faces they give checked against the exact arrangement's answer for every vertex.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "segmentation/planar_map.h"
#include "segmentation/uncut_regions.h"

namespace tl {
namespace {

// An n × n grid of vertices on [0, n−1]², vertex index y·n + x, two triangles per square.
TriMesh2 grid_mesh(int n, double spacing = 1.0) {
  TriMesh2 m;
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) m.points.push_back({spacing * x, spacing * y});
  for (int y = 0; y + 1 < n; ++y)
    for (int x = 0; x + 1 < n; ++x) {
      const auto v = static_cast<uint32_t>(y * n + x), w = static_cast<uint32_t>(n);
      m.triangles.push_back({v, v + 1, v + w + 1});
      m.triangles.push_back({v, v + w + 1, v + w});
    }
  return m;
}

TEST(UncutRegions, MeshEdgesAreUniqueAndSorted) {
  const TriMesh2 m = grid_mesh(3);
  const auto edges = mesh_edges(m);
  // 3 × 3 vertices: 6 horizontal, 6 vertical and 4 diagonal edges.
  EXPECT_EQ(edges.size(), 16u);
  for (std::size_t i = 0; i < edges.size(); ++i) {
    EXPECT_LT(edges[i][0], edges[i][1]);
    if (i > 0) {
      EXPECT_LT(edges[i - 1], edges[i]);
    }
  }
}

TEST(UncutRegions, WorkedExampleOfTheHeader) {
  const TriMesh2 m = grid_mesh(3);
  const auto edges = mesh_edges(m);
  const std::vector<char> all(9, 1);
  const std::vector<int> group(9, 0);
  // Between the first and second column: {column 0} and {columns 1, 2}.
  const UncutRegions split =
      uncut_regions(m.points, edges, all, group, {{Vec2{0.5, -1}, Vec2{0.5, 3}}}, 1e-9);
  EXPECT_EQ(split.representatives, (std::vector<uint32_t>{0, 1}));
  for (uint32_t v = 0; v < 9; ++v) EXPECT_EQ(split.region[v], v % 3 == 0 ? 0u : 1u) << v;
  // Through the middle column's vertices: each of them alone, the outer columns apart.
  const UncutRegions through =
      uncut_regions(m.points, edges, all, group, {{Vec2{1, -1}, Vec2{1, 3}}}, 1e-9);
  EXPECT_EQ(through.representatives, (std::vector<uint32_t>{0, 1, 2, 4, 7}));
  // A segment passing within the tolerance of a vertex isolates it too.
  const UncutRegions near = uncut_regions(m.points, edges, all, group,
                                          {{Vec2{1 + 1e-12, 0.5}, Vec2{1 + 1e-12, 1.5}}}, 1e-9);
  EXPECT_EQ(near.region[4], 4u);
  EXPECT_EQ(near.region[3], 0u);
}

TEST(UncutRegions, GroupsAndMembersAreRespected) {
  const TriMesh2 m = grid_mesh(3);
  const auto edges = mesh_edges(m);
  std::vector<char> member(9, 1);
  member[4] = 0;                                            // the centre takes no part
  const std::vector<int> group{0, 0, 1, 0, 0, 1, 0, 0, 1};  // column 2 was another face
  const UncutRegions r = uncut_regions(m.points, edges, member, group, {}, 1e-9);
  EXPECT_EQ(r.region[4], UncutRegions::kNotMember);
  EXPECT_EQ(r.representatives, (std::vector<uint32_t>{0, 2}));
  for (uint32_t v : {0u, 1u, 3u, 6u, 7u}) EXPECT_EQ(r.region[v], 0u) << v;
  for (uint32_t v : {2u, 5u, 8u}) EXPECT_EQ(r.region[v], 2u) << v;
}

// The oracle: the arrangement located every vertex by itself; one exact query per region must
// give every vertex the same face. Lines cross, pass exactly through vertices and along mesh
// edges, and curve between them.
TEST(UncutRegions, OneQueryPerRegionGivesEveryVertexItsExactFace) {
  constexpr int n = 41;
  const double h = 1.0 / (n - 1);
  const TriMesh2 m = grid_mesh(n, h);
  PlanarMap map({LineOrigin::kBoundary, LineOrigin::kSeparatrix});
  std::vector<std::vector<Vec2>> lines = {
      {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0, 0}},  // the domain
      {{0, 0.5}, {1, 0.5}},                      // along a row of vertices (y = 20 h)
      {{0.3 * h, 0}, {1, 1 - 0.7 * h}},          // a diagonal between vertices
      {{13 * h, 0}, {13 * h, 1}},                // along a column
  };
  std::vector<Vec2> circle;  // a circle sampled coarsely, crossing many mesh edges
  for (int k = 0; k <= 97; ++k) {
    const double a = 2 * std::numbers::pi * k / 97;
    circle.push_back({0.6 + 0.27 * std::cos(a), 0.4 + 0.23 * std::sin(a)});
  }
  lines.push_back(circle);
  map.insert(lines, {0, 1, 1, 1, 1});
  map.snapshot();
  const std::vector<int> exact = map.locate(m.points);

  const std::vector<char> all(m.points.size(), 1);
  const std::vector<int> group(m.points.size(), 0);
  const UncutRegions r = uncut_regions(m.points, mesh_edges(m), all, group, map.segments(), 1e-9);
  std::vector<Vec2> queries;
  for (uint32_t v : r.representatives) queries.push_back(m.points[v]);
  const std::vector<int> found = map.locate(queries);
  // Far fewer queries than vertices: the faces plus the vertices on lines.
  EXPECT_LT(r.representatives.size(), m.points.size() / 4);
  int faces_seen = 0, on_lines = 0;
  for (uint32_t v = 0; v < m.points.size(); ++v) {
    const auto at =
        std::lower_bound(r.representatives.begin(), r.representatives.end(), r.region[v]);
    ASSERT_NE(at, r.representatives.end());
    EXPECT_EQ(found[static_cast<std::size_t>(at - r.representatives.begin())], exact[v]) << v;
    faces_seen = std::max(faces_seen, exact[v] + 1);
    on_lines += exact[v] < 0;
  }
  EXPECT_GE(faces_seen, 6);  // the lines really cut the domain
  EXPECT_GE(on_lines, 2 * n);
}

}  // namespace
}  // namespace tl
