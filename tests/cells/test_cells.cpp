// Cell geometry: resampling, constrained Delaunay triangulation, the (s,t) map and the
// barycentroids, on synthetic polygons and on the built-in fields.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>

#include "cells/barycentroid.h"
#include "cells/cell_geometry.h"
#include "cells/cells_io.h"
#include "cells/resample.h"
#include "cells/triangulate.h"
#include "common/grid_field.h"
#include "field/geometry2.h"
#include "sources/builtin_field.h"
#include "sources/cantilever.h"
#include "sources/plane_cut.h"

namespace tl {
namespace {

bool inside(const std::vector<Vec2>& poly, Vec2 p) {
  return point_in_polygon(poly, p);
}
double area(const std::vector<Vec2>& p) {
  return signed_area(p);
}

// Densely sampled polygons (counter-clockwise) from corner lists.
std::vector<Vec2> densify(const std::vector<Vec2>& corners, int per_edge = 8) {
  std::vector<Vec2> out;
  for (std::size_t i = 0; i < corners.size(); ++i)
    for (int k = 0; k < per_edge; ++k)
      out.push_back(corners[i] + (static_cast<double>(k) / per_edge) *
                                     (corners[(i + 1) % corners.size()] - corners[i]));
  return out;
}

std::vector<Vec2> l_shape() {
  return densify({{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}});
}
std::vector<Vec2> u_shape() {
  return densify({{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}});
}
std::vector<Vec2> comb() {
  std::vector<Vec2> c = {{0, 0}, {5, 0}, {5, 3}};
  for (int k = 4; k >= 0; --k) {
    c.push_back({k + 0.8, 3});
    c.push_back({k + 0.8, 1});
    c.push_back({k + 0.2, 1});
    c.push_back({k + 0.2, 3});
  }
  c.push_back({0, 3});
  c.erase(c.begin() + 3);  // (4.8, 3) duplicates the corner's x: keep the tooth
  return densify(c, 4);
}
std::vector<Vec2> spiral() {
  // A thick spiral arm: outer edge r = 1 + 0.25·θ, inner edge r = 0.6 + 0.25·θ, θ in [0, 3π].
  std::vector<Vec2> out, back;
  for (int k = 0; k <= 150; ++k) {
    const double th = 3 * std::numbers::pi * k / 150;
    out.push_back({(1 + 0.25 * th) * std::cos(th), (1 + 0.25 * th) * std::sin(th)});
    back.push_back({(0.6 + 0.25 * th) * std::cos(th), (0.6 + 0.25 * th) * std::sin(th)});
  }
  out.insert(out.end(), back.rbegin(), back.rend());
  if (area(out) < 0) std::reverse(out.begin(), out.end());
  return out;
}

std::vector<Vec2> centroids(const CellTriangulation& t) {
  std::vector<Vec2> c;
  for (const auto& tri : t.triangles)
    c.push_back((1.0 / 3) * (t.points[tri[0]] + t.points[tri[1]] + t.points[tri[2]]));
  return c;
}

TEST(Resample, SpacingWithinTheIntervalAndEndsKept) {
  std::vector<Vec2> line;
  for (int k = 0; k <= 97; ++k) {  // irregular spacing along a gentle arc
    const double s = std::pow(k / 97.0, 1.7) * 3;
    line.push_back({s, 0.1 * std::sin(s)});
  }
  const ResampleResult r = resample_polyline(line, 0.05, 0.15, 10);
  EXPECT_EQ(r.points.front().x, line.front().x);
  EXPECT_EQ(r.points.back().x, line.back().x);
  int outside = 0;
  for (std::size_t i = 0; i + 1 < r.points.size(); ++i) {
    const double d = length(r.points[i + 1] - r.points[i]);
    outside += d < 0.05 || d > 0.15;
  }
  EXPECT_LE(outside, r.kept_by_angle);
  // A sharp corner is kept by the angle criterion.
  const ResampleResult corner =
      resample_polyline(densify({{0, 0}, {1, 0}, {1, 1}}, 10), 0.3, 0.5, 10);
  bool has_corner = false;
  for (const Vec2& p : corner.points) has_corner |= length(p - Vec2{1, 0}) < 1e-12;
  EXPECT_TRUE(has_corner);
  EXPECT_GT(corner.kept_by_angle, 0);
}

TEST(Triangulate, NonConvexAndHoledPolygons) {
  const std::vector<Vec2> hole_outer = densify({{0, 0}, {4, 0}, {4, 4}, {0, 4}});
  std::vector<Vec2> hole = densify({{1, 1}, {3, 1}, {3, 3}, {1, 3}});
  std::reverse(hole.begin(), hole.end());  // clockwise
  const std::vector<std::vector<std::vector<Vec2>>> cases = {
      {l_shape()}, {u_shape()}, {comb()}, {spiral()}, {hole_outer, hole}};
  for (std::size_t c = 0; c < cases.size(); ++c) {
    const auto& loops = cases[c];
    const CellTriangulation t = triangulate_cell(loops, 0.2);
    ASSERT_FALSE(t.triangles.empty()) << c;
    double sum = 0;
    for (const auto& tri : t.triangles) {
      const double a =
          0.5 * cross(t.points[tri[1]] - t.points[tri[0]], t.points[tri[2]] - t.points[tri[0]]);
      EXPECT_GT(a, 0) << "case " << c;
      sum += a;
    }
    double expected = area(loops[0]);
    for (std::size_t h = 1; h < loops.size(); ++h)
      expected += area(loops[h]);  // holes are clockwise
    EXPECT_NEAR(sum, expected, 1e-9 * expected) << "case " << c;
    for (const Vec2& p : centroids(t)) {
      EXPECT_TRUE(inside(loops[0], p)) << "case " << c;
      for (std::size_t h = 1; h < loops.size(); ++h)
        EXPECT_FALSE(inside(loops[h], p)) << "case " << c;
    }
    // Every boundary segment is an edge of the triangulation.
    std::map<std::pair<uint32_t, uint32_t>, int> edges;
    for (const auto& tri : t.triangles)
      for (int k = 0; k < 3; ++k)
        edges[{std::min(tri[k], tri[(k + 1) % 3]), std::max(tri[k], tri[(k + 1) % 3])}]++;
    std::size_t at = 0;
    for (const auto& loop : loops) {
      for (std::size_t i = 0; i < loop.size(); ++i) {
        const uint32_t a = t.loop_index[at + i], b = t.loop_index[at + (i + 1) % loop.size()];
        EXPECT_TRUE(edges.count({std::min(a, b), std::max(a, b)}))
            << "case " << c << " segment " << i;
      }
      at += loop.size();
    }
    EXPECT_GT(t.points.size(), t.boundary_points) << "Steiner points expected, case " << c;
  }
}

Vec2 barycentroid_of(const std::vector<Vec2>& poly) {
  const CellTriangulation t = triangulate_cell({poly}, 0);
  return barycentroid(poly, centroids(t)).point;
}

TEST(Barycentroid, InsideAnyShape) {
  for (const auto& poly :
       {densify({{0, 0}, {3, 0}, {1, 2}}), l_shape(), u_shape(), comb(), spiral()}) {
    const Vec2 b = barycentroid_of(poly);
    EXPECT_TRUE(inside(poly, b)) << b.x << ", " << b.y;
  }
  // The U is a real test: its area centroid falls outside it, the barycentroid does not.
  const std::vector<Vec2> u = u_shape();
  const CellTriangulation t = triangulate_cell({u}, 0);
  Vec2 centroid{0, 0};
  double total = 0;
  for (const auto& tri : t.triangles) {
    const double a =
        0.5 * cross(t.points[tri[1]] - t.points[tri[0]], t.points[tri[2]] - t.points[tri[0]]);
    centroid = centroid + (a / 3) * (t.points[tri[0]] + t.points[tri[1]] + t.points[tri[2]]);
    total += a;
  }
  EXPECT_FALSE(inside(u, (1 / total) * centroid));
  EXPECT_TRUE(inside(u, barycentroid_of(u)));
}

TEST(Barycentroid, CentreOfSymmetricShapes) {
  std::vector<Vec2> hexagon;
  for (int k = 0; k < 6; ++k)
    hexagon.push_back(
        {2 + std::cos(k * std::numbers::pi / 3), -1 + std::sin(k * std::numbers::pi / 3)});
  const Vec2 h = barycentroid_of(densify(hexagon, 6));
  EXPECT_NEAR(h.x, 2, 1e-3);
  EXPECT_NEAR(h.y, -1, 1e-3);
  const Vec2 r = barycentroid_of(densify({{0, 0}, {3, 0}, {3, 1}, {0, 1}}, 12));
  EXPECT_NEAR(r.x, 1.5, 1e-3);
  EXPECT_NEAR(r.y, 0.5, 1e-3);
}

// The result is a minimum of f, not a point where the descent gave up: no point a small step
// away in any of 16 directions is lower (on the fields' cells the gradient descent before
// Newton had stopped up to 0.7 % above the minimum Newton finds; one Newton step fails this).
TEST(Barycentroid, IsALocalMinimumOfTheMeanInteriorDistance) {
  std::vector<Vec2> ellipse;  // long and thin: f is a shallow valley along its axis
  for (int k = 0; k < 96; ++k)
    ellipse.push_back(
        {6 * std::cos(k * std::numbers::pi / 48), std::sin(k * std::numbers::pi / 48)});
  for (const auto& poly : {l_shape(), u_shape(), comb(), spiral(), ellipse,
                           densify({{0, 0}, {8, 0}, {8, 0.5}, {0, 0.5}}, 24)}) {
    const CellTriangulation t = triangulate_cell({poly}, 0);
    const BarycentroidResult b = barycentroid(poly, centroids(t));
    const double f0 = mean_interior_distance(poly, b.point);
    EXPECT_EQ(f0, b.mean_distance);  // the value reported is f at the point
    double extent = 0;
    for (const Vec2& p : poly) extent = std::max(extent, length(p - b.point));
    for (const double r : {1e-2 * extent, 1e-3 * extent})
      for (int k = 0; k < 16; ++k) {
        const Vec2 q = b.point + r * Vec2{std::cos(k * std::numbers::pi / 8),
                                          std::sin(k * std::numbers::pi / 8)};
        if (!inside(poly, q)) continue;
        EXPECT_GE(mean_interior_distance(poly, q), f0 * (1 - 1e-12))
            << "direction " << k << " at " << r << " from " << b.point.x << ", " << b.point.y;
      }
  }
}

TEST(Barycentroid, InvariantUnderRotationAndTranslation) {
  const std::vector<Vec2> poly = l_shape();
  const Vec2 b = barycentroid_of(poly);
  const double a = 0.7;
  const Vec2 shift{5, -3};
  const auto move = [&](Vec2 p) {
    return Vec2{std::cos(a) * p.x - std::sin(a) * p.y, std::sin(a) * p.x + std::cos(a) * p.y} +
           shift;
  };
  std::vector<Vec2> moved;
  for (const Vec2& p : poly) moved.push_back(move(p));
  const Vec2 bm = barycentroid_of(moved);
  EXPECT_NEAR(length(bm - move(b)), 0, 1e-7);  // measured 8.7e-9: rounding of the rotation
}

TEST(CellGeometry, TwoPointLoadWholeChain) {
  const TensorField2 f = sample_plane_cut(two_point_load(), parse_axis_plane("z=0.5", 1.0), 97, 97);
  const Segmentation s = segment_field(f);
  const CellGeometry g = build_cell_geometry(f, s);
  ASSERT_EQ(g.cells.size(), s.cells.size());
  int quad_maps = 0;
  for (const CellMesh& m : g.cells) {
    ASSERT_FALSE(m.triangles.empty()) << "cell " << m.cell;
    // Barycentroid inside its cell's triangulation.
    bool in = false;
    for (const auto& t : m.triangles) {
      const Vec2 a = m.points[t[0]], b = m.points[t[1]], c = m.points[t[2]], p = m.barycentroid;
      in |= cross(b - p, c - p) >= 0 && cross(c - p, a - p) >= 0 && cross(a - p, b - p) >= 0;
    }
    EXPECT_TRUE(in) << "cell " << m.cell;
    // Area kept by resampling.
    const Cell& cell = s.cells[m.cell];
    EXPECT_LT(std::abs(m.area - cell.area), 0.005 * cell.area) << "cell " << m.cell;
    if (cell.cls == CellClass::kQuad) {
      EXPECT_EQ(m.parameterization, Parameterization::kQuad) << "cell " << m.cell;
    }
    if (m.parameterization != Parameterization::kQuad) continue;
    ++quad_maps;
    for (const auto& t : m.triangles)
      EXPECT_GE(cross(m.st[t[1]] - m.st[t[0]], m.st[t[2]] - m.st[t[0]]), 0) << "cell " << m.cell;
    for (std::size_t i = 0; i < m.outer_points; ++i) {
      const Vec2 st = m.st[i];
      EXPECT_LT(std::min({st.x, 1 - st.x, st.y, 1 - st.y}), 1e-12)
          << "boundary point off the square, cell " << m.cell;
    }
    for (const Vec2& st : m.st)
      EXPECT_TRUE(st.x >= -1e-12 && st.x <= 1 + 1e-12 && st.y >= -1e-12 && st.y <= 1 + 1e-12);
  }
  // Most quad cells get a quad map (the cells are wide: segmentation keeps lines d_sep apart).
  int quad_cells = 0;
  for (const Cell& c : s.cells) quad_cells += c.cls == CellClass::kQuad;
  EXPECT_GT(quad_maps, 40);
  EXPECT_GE(quad_maps, quad_cells * 9 / 10);
  // Spacing of the resampled chains: inside [d_min, d_max] (1 % slack: chords of arcs), except
  // vertices kept by the angle criterion, chains shorter than d_min, and chains beside a cell
  // too small to resample (they keep their exact vertices).
  int outside = 0, resampled = 0, untouched = 0;
  for (std::size_t c = 0; c < g.chains.size(); ++c) {
    if (g.chains[c] == s.chains[c].points) {
      ++untouched;
      continue;
    }
    ++resampled;
    double total = 0;
    for (std::size_t i = 0; i + 1 < g.chains[c].size(); ++i)
      total += length(g.chains[c][i + 1] - g.chains[c][i]);
    if (total < g.stats.d_min) continue;
    for (std::size_t i = 0; i + 1 < g.chains[c].size(); ++i) {
      const double d = length(g.chains[c][i + 1] - g.chains[c][i]);
      outside += d < 0.99 * g.stats.d_min || d > 1.01 * g.stats.d_max;
    }
  }
  std::printf(
      "chains: %d resampled, %d kept as they were; %d spacings outside [d_min, d_max], %d vertices "
      "kept by angle\n",
      resampled, untouched, outside, g.stats.kept_by_angle);
  EXPECT_LE(outside, 2 * g.stats.kept_by_angle);
  EXPECT_GT(resampled, 0);
  // Exactly the chains beside a cell narrower than 2·d_max (2·area/perimeter) are kept as
  // they were.
  std::vector<double> chain_len(s.chains.size(), 0), narrowest(s.chains.size(), 1e300);
  for (std::size_t c = 0; c < s.chains.size(); ++c)
    for (std::size_t i = 0; i + 1 < s.chains[c].points.size(); ++i)
      chain_len[c] += length(s.chains[c].points[i + 1] - s.chains[c].points[i]);
  for (const Cell& cell : s.cells) {
    double perimeter = 0;
    for (const ChainUse& u : cell.outer) perimeter += chain_len[u.chain];
    for (const ChainUse& u : cell.outer)
      narrowest[u.chain] = std::min(narrowest[u.chain], 2 * cell.area / perimeter);
  }
  for (std::size_t c = 0; c < s.chains.size(); ++c) {
    if (narrowest[c] < 2 * g.stats.d_max) {
      EXPECT_EQ(g.chains[c], s.chains[c].points) << "chain " << c;
    }
  }
  // Shared chains: both neighbours hold exactly the resampled chain's points.
  for (std::size_t c = 0; c < g.chains.size(); ++c) {
    std::vector<uint32_t> users;
    for (const Cell& cell : s.cells)
      for (const ChainUse& u : cell.outer)
        if (u.chain == c) users.push_back(cell.id);
    for (uint32_t id : users) {
      const CellMesh& m = g.cells[id];
      for (const Vec2& p : g.chains[c]) {
        bool found = false;
        for (std::size_t i = 0; i < m.outer_points && !found; ++i)
          found = m.points[i].x == p.x && m.points[i].y == p.y;
        EXPECT_TRUE(found) << "chain " << c << " point missing in cell " << id;
      }
    }
  }
}

TEST(CellGeometry, CacheRoundTripAndCorruption) {
  const TensorField2 f = sample_plane_cut(two_point_load(), parse_axis_plane("z=0.5", 1.0), 33, 33);
  const Segmentation s = segment_field(f);
  const CellGeometry g = build_cell_geometry(f, s);
  const auto dir =
      std::filesystem::temp_directory_path() / ("tl-cells-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "cells.bin").string(),
                    key = cell_geometry_cache_key("0123456789abcdef", {});
  save_cell_geometry(g, path, key);
  std::string why;
  const auto back = load_cell_geometry(path, key, why);
  ASSERT_TRUE(back) << why;
  ASSERT_EQ(back->cells.size(), g.cells.size());
  for (std::size_t i = 0; i < g.cells.size(); ++i) {
    EXPECT_EQ(back->cells[i].points, g.cells[i].points);
    EXPECT_EQ(back->cells[i].st, g.cells[i].st);
    EXPECT_EQ(back->cells[i].triangles, g.cells[i].triangles);
    EXPECT_EQ(back->cells[i].barycentroid, g.cells[i].barycentroid);
  }
  CellParams other;
  other.resample.max_angle_degrees = 5;
  EXPECT_NE(cell_geometry_cache_key("0123456789abcdef", other), key);
  {
    std::fstream file(path, std::ios::in | std::ios::out | std::ios::binary);
    file.seekg(300);
    char c = 0;
    file.get(c);
    file.seekp(300);
    file.put(static_cast<char>(c ^ 0x55));  // flip bits of one payload byte
  }
  EXPECT_FALSE(load_cell_geometry(path, key, why));
  EXPECT_NE(why.find("checksum"), std::string::npos) << why;
  std::filesystem::remove_all(dir);
}

TEST(CellGeometry, IsoLinesOfTFollowStraightMajorLines) {
  // T = diag(3 + x, 1 + y/2): the major eigenvector is x everywhere, the lines are straight;
  // τ_R varies, so refinement cuts the square into rectangles along both fields.
  const TensorField2 f = testing::grid_field(65, {-1, -1}, {1, 1}, [](Vec2 p) {
    return SymTensor2{3 + p.x, 0.0, 1 + 0.5 * p.y};
  });
  SegmentationParams p;
  p.refine.accuracy = 0.2;
  const Segmentation s = segment_field(f, p);
  const CellGeometry g = build_cell_geometry(f, s);
  double sum = 0;
  int count = 0;
  for (const CellMesh& m : g.cells) {
    if (m.parameterization != Parameterization::kQuad) continue;
    for (const auto& t : m.triangles) {
      // ∇t in the triangle; the iso-t direction is perpendicular to it.
      const Vec2 e1 = m.points[t[1]] - m.points[t[0]], e2 = m.points[t[2]] - m.points[t[0]];
      const double d1 = m.st[t[1]].y - m.st[t[0]].y, d2 = m.st[t[2]].y - m.st[t[0]].y;
      const double det = cross(e1, e2);
      const Vec2 grad{(d1 * e2.y - d2 * e1.y) / det, (d2 * e1.x - d1 * e2.x) / det};
      if (length(grad) == 0) continue;
      const Vec2 iso{-grad.y, grad.x};
      sum += std::acos(std::min(1.0, std::abs(iso.x) / length(iso)));  // angle to the x axis
      ++count;
    }
  }
  ASSERT_GT(count, 100);
  const double mean_degrees = sum / count * 180 / std::numbers::pi;
  std::printf("iso-t lines vs major direction: mean %.3f degrees over %d triangles in %d cells\n",
              mean_degrees, count, g.stats.quad);
  EXPECT_LT(mean_degrees, 2.0);
}

TEST(CellGeometry, OnePointLoadEveryCellHasAnInsideBarycentroid) {
  const TensorField2 f = sample_plane_cut(one_point_load(), parse_axis_plane("z=0.5", 1.0), 97, 97);
  const Segmentation s = segment_field(f);
  const CellGeometry g = build_cell_geometry(f, s);
  for (const CellMesh& m : g.cells) {
    if (m.triangles.empty()) continue;  // reported as parameterization "none"
    bool in = false;
    for (const auto& t : m.triangles) {
      const Vec2 a = m.points[t[0]], b = m.points[t[1]], c = m.points[t[2]], p = m.barycentroid;
      in |= cross(b - p, c - p) >= 0 && cross(c - p, a - p) >= 0 && cross(a - p, b - p) >= 0;
    }
    EXPECT_TRUE(in) << "cell " << m.cell;
    if (m.parameterization == Parameterization::kQuad) {
      for (const auto& t : m.triangles)
        EXPECT_GE(cross(m.st[t[1]] - m.st[t[0]], m.st[t[2]] - m.st[t[0]]), 0);
    }
  }
  EXPECT_LE(g.stats.none, 5);
}

}  // namespace
}  // namespace tl

namespace tl {
namespace {

// Issue 31: the bending beam (src/sources/cantilever.h), tension above the neutral axis and
// compression below. With thresholds in the field's own scale the refinement cuts it into cells
// on either side, whose barycentroids carry the bending: the eigenvalue of larger magnitude is
// positive above and negative below, several times the other one (an elongated glyph), along
// the closed form's principal direction; and no cell is a large part of the beam (before, one
// cell held 90 % of a FEM cantilever, its glyph round, on the neutral axis).
TEST(CellGeometry, CantileverCellsShowTensionAboveAndCompressionBelow) {
  BuiltinField b;
  b.load = "cantilever";
  b.resolution = "257";
  const TensorField2 f = make_builtin_field(b);
  const Cantilever beam;
  const Segmentation s = segment_field(f);
  const CellGeometry g = build_cell_geometry(f, s);
  int tension = 0, compression = 0;
  double largest = 0, total = 0;
  for (const Cell& c : s.cells) largest = std::max(largest, c.area), total += c.area;
  for (const CellMesh& m : g.cells) {
    const Vec2 p = m.barycentroid;
    if (std::abs(p.y) < beam.depth / 8 || p.x > 0.8 * beam.length) continue;  // shear, free end
    const Eigen2 e = eigen_decompose(m.barycentroid_tensor);
    const Eigen2 exact = eigen_decompose(beam.stress_at(p));
    const bool major_dominates = std::abs(e.lambda1) > std::abs(e.lambda2);
    const double dominant = major_dominates ? e.lambda1 : e.lambda2;
    const double other = major_dominates ? e.lambda2 : e.lambda1;
    const Vec2 dir = major_dominates ? e.major : e.minor;
    const Vec2 exact_dir = major_dominates ? exact.major : exact.minor;
    const double degrees =
        std::acos(std::min(1.0, std::abs(dot(dir, exact_dir)))) * 180 / std::numbers::pi;
    EXPECT_LT(degrees, 10) << "cell " << m.cell << " at " << p.x << "," << p.y;
    EXPECT_EQ(dominant > 0, p.y > 0) << "cell " << m.cell << " at " << p.x << "," << p.y;
    if (std::abs(dominant) > 3 * std::abs(other)) (p.y > 0 ? tension : compression) += 1;
  }
  std::printf(
      "cantilever 257x26: %zu cells, largest %.1f %% of the beam; elongated glyphs: %d in "
      "tension above the axis, %d in compression below\n",
      s.cells.size(), 100 * largest / total, tension, compression);
  EXPECT_GE(tension, 5);
  EXPECT_GE(compression, 5);
  EXPECT_LT(largest, 0.15 * total);
}

}  // namespace
}  // namespace tl
