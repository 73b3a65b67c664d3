// Ellipsoid glyphs: the exact intersection against a brute-force root search, normals and
// bounds, placement inside cells, and the glyph.id channel naming the glyph that was hit.
#include <gtest/gtest.h>

#include "common/layers.h"

#include <cmath>
#include <cstring>
#include <numbers>
#include <random>

#include "cells/cell_geometry.h"
#include "field/geometry2.h"
#include "field/point_locator.h"
#include "glyphs/ellipsoid_lanes.h"
#include "glyphs/glyph_placement.h"
#include "glyphs/superquadric.h"
#include "render/rect_cells_scene.h"
#include "render/render_fixture.h"
#include "segmentation/segmentation.h"
#include "sources/boussinesq.h"
#include "sources/plane_cut.h"

namespace tl {
namespace {

using testing::as;

Ellipsoid random_ellipsoid(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1, 1), r(0.2, 2);
  Ellipsoid e;
  e.centre = {u(rng), u(rng), u(rng)};
  const Vec3 a = normalized({u(rng), u(rng), u(rng)});
  Vec3 b = normalized(cross(a, {u(rng), u(rng), u(rng)}));
  e.axis[0] = a, e.axis[1] = b, e.axis[2] = cross(a, b);
  for (double& radius : e.radius) radius = r(rng);
  return e;
}

double implicit(const Ellipsoid& e, Vec3 p) {
  double s = 0;
  for (int k = 0; k < 3; ++k) s += std::pow(dot(e.axis[k], p - e.centre) / e.radius[k], 2);
  return s - 1;
}

TEST(Ellipsoid, IntersectionMatchesABruteForceRootSearch) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-1, 1);
  int hits = 0, compared = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Ellipsoid e = random_ellipsoid(rng);
    const Vec3 o = e.centre + Vec3{6 * u(rng), 6 * u(rng), 6 + 2 * u(rng)};
    const Vec3 aim = e.centre + Vec3{1.5 * u(rng), 1.5 * u(rng), 1.5 * u(rng)};
    const Vec3 d = 0.7 * (aim - o);  // not unit length: t stays the world parameter
    // Brute force: the first sign change of the implicit function along the ray, bisected.
    const int steps = 20000;
    const double t_end = 3.0;
    double prev = implicit(e, o), min_f = prev, root = -1;
    for (int i = 1; i <= steps && root < 0; ++i) {
      const double t = t_end * i / steps, f = implicit(e, o + t * d);
      min_f = std::min(min_f, f);
      if (prev > 0 && f <= 0) {
        double lo = t_end * (i - 1) / steps, hi = t;
        for (int k = 0; k < 60; ++k) {
          const double mid = 0.5 * (lo + hi);
          (implicit(e, o + mid * d) > 0 ? lo : hi) = mid;
        }
        root = 0.5 * (lo + hi);
      }
      prev = f;
    }
    if (std::abs(min_f) < 1e-3 && root < 0) continue;  // grazing: either answer is right
    EllipsoidHit h;
    const bool hit = intersect(e, o, d, 0, 1e30, h);
    ++compared;
    ASSERT_EQ(hit, root >= 0) << trial;
    if (!hit) continue;
    ++hits;
    EXPECT_NEAR(h.t, root, 1e-9 * (1 + root)) << trial;
    // The normal is the implicit function's gradient direction.
    const Vec3 p = o + h.t * d;
    const double eps = 1e-6;
    const Vec3 g{implicit(e, p + Vec3{eps, 0, 0}) - implicit(e, p - Vec3{eps, 0, 0}),
                 implicit(e, p + Vec3{0, eps, 0}) - implicit(e, p - Vec3{0, eps, 0}),
                 implicit(e, p + Vec3{0, 0, eps}) - implicit(e, p - Vec3{0, 0, eps})};
    EXPECT_NEAR(dot(h.normal, normalized(g)), 1.0, 1e-6);
  }
  EXPECT_GT(compared, 1900);
  EXPECT_GT(hits, 300);
}

// The packet form (ellipsoid_lanes.h) gives every ray the scalar test's bits, whichever lane it
// sits in and however many rays share the call: hits and misses, near and far roots (rays from
// inside, t ranges that cut the near root off), axis-aligned and float-rounded rays.
TEST(Ellipsoid, PacketLanesGiveTheScalarBits) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  std::uniform_int_distribution<int> count_of(1, kBatchLanes), kind_of(0, 3);
  int hits = 0, misses = 0, far_roots = 0;
  const auto same = [](double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; };
  for (int trial = 0; trial < 3000; ++trial) {
    const Ellipsoid e = random_ellipsoid(rng);
    const EllipsoidFrame f = frame_of(e);
    EllipsoidRays rays;
    rays.count = count_of(rng);
    for (int i = 0; i < rays.count; ++i) {
      const auto j = static_cast<std::size_t>(i);
      const int kind = kind_of(rng);
      // Origins outside (above), inside (the centre region), or on an axis-aligned ray; as
      // Embree hands them over: floats.
      Vec3 o = kind == 1 ? e.centre + Vec3{0.1 * u(rng), 0.1 * u(rng), 0.1 * u(rng)}
                         : e.centre + Vec3{4 * u(rng), 4 * u(rng), 5 + u(rng)};
      Vec3 d =
          kind == 2 ? Vec3{0, 0, -1} : 0.7 * (e.centre + Vec3{2 * u(rng), 2 * u(rng), u(rng)} - o);
      const auto fl = [](double v) { return static_cast<double>(static_cast<float>(v)); };
      o = {fl(o.x), fl(o.y), fl(o.z)}, d = {fl(d.x), fl(d.y), fl(d.z)};
      rays.ox[j] = o.x, rays.oy[j] = o.y, rays.oz[j] = o.z;
      rays.dx[j] = d.x, rays.dy[j] = d.y, rays.dz[j] = d.z;
      rays.t_min[j] = kind == 3 ? 5.0 + u(rng) : 0.0;  // may cut the near root off
      rays.t_max[j] = kind == 3 ? 1e30 : 10 + 5 * u(rng);
    }
    const EllipsoidRays given = rays;
    EllipsoidRayHits h;
    intersect(f, rays, h);
    for (int i = 0; i < given.count; ++i) {
      const auto j = static_cast<std::size_t>(i);
      EllipsoidHit one;
      const bool hit =
          intersect(e, {given.ox[j], given.oy[j], given.oz[j]},
                    {given.dx[j], given.dy[j], given.dz[j]}, given.t_min[j], given.t_max[j], one);
      ASSERT_EQ(h.hit[j], hit) << "trial " << trial << ", lane " << i;
      if (!hit) {
        ++misses;
        continue;
      }
      ++hits;
      // The far root: the origin inside, or the near one cut off by t_min.
      if (implicit(e, Vec3{given.ox[j], given.oy[j], given.oz[j]} +
                          0.999 * one.t * Vec3{given.dx[j], given.dy[j], given.dz[j]}) < 0)
        ++far_roots;
      EXPECT_TRUE(same(h.t[j], one.t)) << trial << " " << i << ": " << h.t[j] << " vs " << one.t;
      EXPECT_TRUE(same(h.nx[j], one.normal.x) && same(h.ny[j], one.normal.y) &&
                  same(h.nz[j], one.normal.z))
          << trial << " " << i;
    }
  }
  EXPECT_GT(hits, 3000);
  EXPECT_GT(misses, 3000);
  EXPECT_GT(far_roots, 1000);
}

TEST(Ellipsoid, TheExampleOfTheHeader) {
  Ellipsoid e;
  e.centre = {0, 0, 0};
  e.axis[0] = {1, 0, 0}, e.axis[1] = {0, 1, 0}, e.axis[2] = {0, 0, 1};
  e.radius[0] = 2, e.radius[1] = 1, e.radius[2] = 0.5;
  EllipsoidHit h;
  ASSERT_TRUE(intersect(e, {0, 0, 5}, {0, 0, -1}, 0, 100, h));
  EXPECT_DOUBLE_EQ(h.t, 4.5);
  EXPECT_DOUBLE_EQ(h.normal.z, 1.0);
  EXPECT_FALSE(intersect(e, {0, 0, 5}, {0, 0, -1}, 0, 4.4, h));   // beyond t_max
  ASSERT_TRUE(intersect(e, {0, 0, 5}, {0, 0, -1}, 4.6, 100, h));  // the far side
  EXPECT_DOUBLE_EQ(h.t, 5.5);
}

TEST(Ellipsoid, BoundsAreTight) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int trial = 0; trial < 50; ++trial) {
    const Ellipsoid e = random_ellipsoid(rng);
    const Vec3 h = half_extent(e);
    Vec3 reach{0, 0, 0};
    for (int i = 0; i < 20000; ++i) {
      const Vec3 n = normalized({u(rng), u(rng), u(rng)});
      Vec3 p = e.centre;
      for (int k = 0; k < 3; ++k) p = p + (e.radius[k] * dot(n, e.axis[k])) * e.axis[k];
      const Vec3 d = p - e.centre;
      ASSERT_LE(std::abs(d.x), h.x * (1 + 1e-12));
      ASSERT_LE(std::abs(d.y), h.y * (1 + 1e-12));
      ASSERT_LE(std::abs(d.z), h.z * (1 + 1e-12));
      reach = {std::max(reach.x, std::abs(d.x)), std::max(reach.y, std::abs(d.y)),
               std::max(reach.z, std::abs(d.z))};
    }
    EXPECT_GT(reach.x, 0.97 * h.x);
    EXPECT_GT(reach.y, 0.97 * h.y);
    EXPECT_GT(reach.z, 0.97 * h.z);
  }
}

TEST(GlyphPlacement, EveryBarycentroidGlyphSitsInsideItsCell) {
  const auto& sc = testing::small_scene();
  const std::vector<Ellipsoid> glyphs =
      place_glyphs(sc.field, *sc.locator, sc.cells, GlyphPlacementParams{});
  ASSERT_GT(glyphs.size(), 50u);
  std::vector<const CellMesh*> by_id(sc.segmentation.cells.size(), nullptr);
  for (const CellMesh& c : sc.cells.cells) by_id[c.cell] = &c;
  for (const Ellipsoid& g : glyphs) {
    const CellMesh& c = *by_id.at(g.cell);
    const std::vector<Vec2> outer(c.points.begin(),
                                  c.points.begin() + static_cast<std::ptrdiff_t>(c.outer_points));
    EXPECT_TRUE(point_in_polygon(outer, Vec2{g.centre.x, g.centre.y})) << "cell " << g.cell;
    // Axes along the eigenvectors, radii F(λ) times one scale: the ratio is F(λ1)/F(λ2).
    const Eigen2 e = eigen_decompose(g.tensor);
    const EigenvalueMapping f;
    EXPECT_NEAR(g.radius[0] / g.radius[1], f(e.lambda1) / f(e.lambda2), 1e-12);
    EXPECT_NEAR(std::abs(g.axis[0].x * e.major.x + g.axis[0].y * e.major.y), 1.0, 1e-12);
  }
}

// Whether q lies in one of the cell's triangles (holes excluded by construction).
bool inside_cell(const CellMesh& c, Vec2 q) {
  for (const auto& t : c.triangles) {
    const Vec2 a = c.points[t[0]], b = c.points[t[1]], d = c.points[t[2]];
    if (cross(b - a, q - a) >= -1e-15 && cross(d - b, q - b) >= -1e-15 &&
        cross(a - d, q - d) >= -1e-15)
      return true;
  }
  return false;
}

// A point of the glyph's in-plane outline: the ellipse, or the superellipse
// (|x|^(2/α) + |y|^(2/α) = 1: x = ±|cos θ|^α, y = ±|sin θ|^α).
Vec2 on_ellipse(const Ellipsoid& g, double angle) {
  const double alpha = g.superquadric_alpha > 0 ? g.superquadric_alpha : 1;
  const double c = std::copysign(std::pow(std::abs(std::cos(angle)), alpha), std::cos(angle));
  const double s = std::copysign(std::pow(std::abs(std::sin(angle)), alpha), std::sin(angle));
  return Vec2{g.centre.x, g.centre.y} + (g.radius[0] * c) * Vec2{g.axis[0].x, g.axis[0].y} +
         (g.radius[1] * s) * Vec2{g.axis[1].x, g.axis[1].y};
}

// The outline's gauge at q: < 1 inside.
double ellipse_value(const Ellipsoid& g, Vec2 q) {
  const Vec2 d = q - Vec2{g.centre.x, g.centre.y};
  const double u = dot(d, Vec2{g.axis[0].x, g.axis[0].y}) / g.radius[0];
  const double v = dot(d, Vec2{g.axis[1].x, g.axis[1].y}) / g.radius[1];
  return g.superquadric_alpha > 0 ? superquadric_gauge(u, v, g.superquadric_alpha)
                                  : std::sqrt(u * u + v * v);
}

// One glyph per cell with one scale, shrunk where the cell is too small: every glyph's outline
// lies inside its own cell, and no two glyphs overlap — on the two built-in loads at 97², as
// ellipsoids and as superquadrics.
TEST(GlyphPlacement, GlyphsStayInsideTheirCellsAndNeverOverlap) {
  for (const GlyphShape shape : {GlyphShape::kEllipsoid, GlyphShape::kSuperquadric})
    for (const bool two : {true, false}) {
      const TensorField2 field = sample_plane_cut(two ? two_point_load() : one_point_load(),
                                                  parse_axis_plane("z=0.5", 1.0), 97, 97);
      const Segmentation seg = segment_field(field);
      const CellGeometry cells = build_cell_geometry(field, seg);
      const PointLocator locator(field.mesh);
      GlyphPlacementParams p;
      p.mapping = {1.0, 0.9};
      p.shape = shape;
      GlyphPlacementStats stats;
      const std::vector<Ellipsoid> glyphs = place_glyphs(field, locator, cells, p, &stats);
      ASSERT_GT(glyphs.size(), 25u);  // one per barycentroid cell: 34 on the 97² one-point load
      std::vector<const CellMesh*> by_id(seg.cells.size(), nullptr);
      for (const CellMesh& c : cells.cells) by_id[c.cell] = &c;
      int unshrunk = 0;
      for (const Ellipsoid& g : glyphs) {
        const CellMesh& c = *by_id.at(g.cell);
        for (int k = 0; k < 256; ++k)
          ASSERT_TRUE(inside_cell(c, on_ellipse(g, 2 * std::numbers::pi * k / 256)))
              << (two ? "two" : "one") << "-point load, cell " << g.cell;
        // Radii of Eq. 2 on λ̂ times one scale, or less (shrunk): never more.
        const Eigen2 e = eigen_decompose(g.tensor);
        const EigenvalueMapping f = p.mapping;
        const double k = g.radius[0] / f(e.lambda1);
        EXPECT_NEAR(g.radius[1] / f(e.lambda2), k, 1e-9 * k);
        EXPECT_LE(k, stats.scale * (1 + 1e-12));
        unshrunk += k >= stats.scale * (1 - 1e-12);
      }
      EXPECT_EQ(unshrunk + stats.shrunk, static_cast<int>(glyphs.size()));
      EXPECT_GT(unshrunk, 10);  // the one scale is not a fiction
      for (std::size_t i = 0; i < glyphs.size(); ++i)
        for (std::size_t j = 0; j < glyphs.size(); ++j) {
          if (i == j) continue;
          const Ellipsoid &a = glyphs[i], &b = glyphs[j];
          const double reach =
              std::max(a.radius[0], a.radius[1]) + std::max(b.radius[0], b.radius[1]);
          if (length(Vec2{a.centre.x - b.centre.x, a.centre.y - b.centre.y}) > reach) continue;
          for (int k = 0; k < 256; ++k)
            ASSERT_GE(ellipse_value(b, on_ellipse(a, 2 * std::numbers::pi * k / 256)), 1.0)
                << "glyphs " << i << " and " << j << " overlap";
        }
    }
}

// fit "scale" (issue 33, item 6): one scale small enough for every glyph — each drawn at it
// (Eq. 2's radii times that scale, none shrunk), each inside its own cell, and the scale the
// one at which the tightest glyph just reaches 0.9 of its cell's room.
TEST(GlyphPlacement, OneScaleForAllFitsEveryGlyphAtThatScale) {
  const TensorField2 field =
      sample_plane_cut(one_point_load(), parse_axis_plane("z=0.5", 1.0), 97, 97);
  const Segmentation seg = segment_field(field);
  const CellGeometry cells = build_cell_geometry(field, seg);
  const PointLocator locator(field.mesh);
  GlyphPlacementParams p;
  p.mapping = {1.0, 0.9};
  p.fit = GlyphFit::kScale;
  GlyphPlacementStats stats;
  const std::vector<Ellipsoid> glyphs = place_glyphs(field, locator, cells, p, &stats);
  ASSERT_GT(glyphs.size(), 25u);
  EXPECT_EQ(stats.shrunk, 0);
  std::vector<const CellMesh*> by_id(seg.cells.size(), nullptr);
  for (const CellMesh& c : cells.cells) by_id[c.cell] = &c;
  double tightest = INFINITY;
  for (const Ellipsoid& g : glyphs) {
    const Eigen2 e = eigen_decompose(g.tensor);
    EXPECT_NEAR(g.radius[0], stats.scale * p.mapping(e.lambda1), 1e-12);
    EXPECT_NEAR(g.radius[1], stats.scale * p.mapping(e.lambda2), 1e-12);
    const CellMesh& c = *by_id.at(g.cell);
    for (int k = 0; k < 256; ++k)
      ASSERT_TRUE(inside_cell(c, on_ellipse(g, 2 * std::numbers::pi * k / 256))) << g.cell;
    tightest = std::min(tightest, glyph_fit(cell_boundary_edges(c), g));
  }
  EXPECT_NEAR(tightest, 1 / kGlyphFill, 1e-9);  // at the scale, the tightest fills 0.9
}

TEST(GlyphPlacement, GridPlacementCoversTheDomain) {
  const auto& sc = testing::small_scene();
  GlyphPlacementParams p;
  p.placement = GlyphPlacement::kGrid;
  p.grid_x = 8, p.grid_y = 5;
  EXPECT_EQ(place_glyphs(sc.field, *sc.locator, sc.cells, p).size(), 40u);
}

TEST(GlyphPlacement, BoundaryPointsAreSpheresAtEveryResampledPoint) {
  const auto& sc = testing::small_scene();
  GlyphPlacementParams p;
  p.placement = GlyphPlacement::kBoundaryPoints;
  const std::vector<Ellipsoid> spheres = place_glyphs(sc.field, *sc.locator, sc.cells, p);
  std::size_t points = 0;
  for (const auto& chain : sc.cells.chains) points += chain.size();
  ASSERT_EQ(spheres.size(), points);
  ASSERT_GT(points, 100u);
  for (const Ellipsoid& e : spheres) {
    EXPECT_GT(e.radius[0], 0);
    EXPECT_EQ(e.radius[0], e.radius[1]);
    EXPECT_EQ(e.radius[0], e.radius[2]);
  }
  EXPECT_EQ(spheres.front().centre.x, sc.cells.chains.front().front().x);
}

TEST(GlyphRender, GlyphIdNamesTheGlyphHitAndShadowsDarkenThePlane) {
  // A 3 × 3 grid of round glyphs over one flat cell.
  std::vector<Ellipsoid> glyphs;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) {
      Ellipsoid e;
      e.centre = {0.5 + i, 0.5 + j, 0};
      e.axis[0] = {1, 0, 0}, e.axis[1] = {0, 1, 0}, e.axis[2] = {0, 0, 1};
      e.radius[0] = e.radius[1] = 0.25, e.radius[2] = 0.2;
      e.cell = 0;
      e.tensor = {1, 0, 1};
      glyphs.push_back(e);
    }
  const testing::RectCellsScene scene({{0, 0, 3, 3, {1, 0, 1}}}, 0, 0, 3, 3, 40, glyphs);
  Layer plain;
  plain.kind = ScalarColorLayer{};
  as<ScalarColorLayer>(plain).auto_range = false;  // τ_R = 0 at the middle of a grey map: mid grey
  as<ScalarColorLayer>(plain).map = ColorMap::kGray;
  as<ScalarColorLayer>(plain).lo = -1, as<ScalarColorLayer>(plain).hi = 1;
  GlyphStyle style;
  style.light = {1, 0, 0.5};  // low, from +x: shadows fall towards −x
  const FilmBand lit = scene.render({plain}, 1, style);
  for (std::size_t k = 0; k < glyphs.size(); ++k) {
    int x, y;
    scene.pixel_of(glyphs[k].centre.x, glyphs[k].centre.y, x, y);
    EXPECT_EQ(lit.at(x, y).glyph_id, k);
    EXPECT_EQ(lit.at(x, y).cell_id, 0u);
    EXPECT_NEAR(lit.at(x, y).z, 4 - 0.2, 2e-3);  // the top of the glyph, seen from z = 4
    scene.pixel_of(glyphs[k].centre.x + 0.4, glyphs[k].centre.y + 0.4, x, y);
    EXPECT_EQ(lit.at(x, y).glyph_id, kNoCell);  // the plane between glyphs
  }
  style.shadows = true;
  const FilmBand shadowed = scene.render({plain}, 1, style);
  int x, y;
  scene.pixel_of(1.5 - 0.3, 1.5, x, y);  // just beside the middle glyph, away from the light
  EXPECT_LT(shadowed.at(x, y).g, 0.9 * lit.at(x, y).g);
  scene.pixel_of(1.5 + 0.3, 1.5, x, y);  // on the lit side
  EXPECT_EQ(shadowed.at(x, y).g, lit.at(x, y).g);
}

// fit "clip": a glyph larger than its cell is drawn at its scale but cut at the cell's sides —
// the neighbour's plane shows where it would overhang; inside its cell it is the same glyph.
TEST(GlyphRender, ClipCutsAGlyphAtItsCellsSides) {
  Ellipsoid e;
  e.centre = {0.5, 0.5, 0};
  e.axis[0] = {1, 0, 0}, e.axis[1] = {0, 1, 0}, e.axis[2] = {0, 0, 1};
  e.radius[0] = 0.8, e.radius[1] = 0.3, e.radius[2] = 0.2;  // reaches x = 1.3, into cell 1
  e.cell = 0;
  e.tensor = {1, 0, 1};
  const std::vector<testing::RectCell> rects = {{0, 0, 1, 1, {1, 0, 1}}, {1, 0, 2, 1, {1, 0, 1}}};
  const testing::RectCellsScene whole(rects, 0, 0, 2, 1, 40, {e});
  const testing::RectCellsScene clipped(rects, 0, 0, 2, 1, 40, {e}, /*clip_glyphs=*/true);
  Layer plain;
  plain.kind = ScalarColorLayer{};
  const FilmBand a = whole.render({plain}), b = clipped.render({plain});
  int x, y;
  whole.pixel_of(1.15, 0.5, x, y);  // over cell 1
  EXPECT_EQ(a.at(x, y).glyph_id, 0u);
  EXPECT_EQ(b.at(x, y).glyph_id, kNoCell);
  EXPECT_EQ(b.at(x, y).cell_id, 1u);
  int inside = 0, same = 0;
  for (int py = 0; py < whole.height; ++py)
    for (int px = 0; px < whole.width / 2 - 1; ++px) {  // the pixels over cell 0
      inside += a.at(px, py).glyph_id == 0;
      same += a.at(px, py).glyph_id == 0 && b.at(px, py).glyph_id == 0 &&
              a.at(px, py).r == b.at(px, py).r;
    }
  EXPECT_GT(inside, 200);
  EXPECT_EQ(same, inside);  // inside its cell, the same glyph bit for bit
}

// Shadow rays go as packets of a block's plane hits: the pixels may not depend on the tile
// size (which changes which lanes of a packet are in the tile) nor, beyond rays exactly through
// an edge, on the tracer (the reference one sends shadow rays one by one).
TEST(Glyphs, ShadowPacketsGiveTheSameBitsForAnyTileAndAgreeWithSingleRays) {
  std::vector<Ellipsoid> glyphs;
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i) {
      Ellipsoid e;
      e.centre = {0.5 + i, 0.5 + j, 0};
      e.axis[0] = {std::cos(0.4 * i), std::sin(0.4 * i), 0};
      e.axis[1] = {-std::sin(0.4 * i), std::cos(0.4 * i), 0};
      e.axis[2] = {0, 0, 1};
      e.radius[0] = 0.35, e.radius[1] = 0.2, e.radius[2] = 0.25;
      e.tensor = {1, 0, 1};
      glyphs.push_back(e);
    }
  const testing::RectCellsScene scene({{0, 0, 3, 3, {1, 0, 1}}}, 0, 0, 3, 3, 45, glyphs);
  Layer plain;
  plain.kind = ScalarColorLayer{};
  GlyphStyle style;
  style.light = {1, 0.5, 0.6};
  style.shadows = true;
  const FilmBand reference = scene.render({plain}, 2, style, {}, 32);
  const FilmBand without = scene.render({plain}, 2, GlyphStyle{}, {}, 32);
  int darker = 0;
  for (std::size_t i = 0; i < reference.pixels.size(); ++i)
    darker += reference.pixels[i].g < without.pixels[i].g;
  EXPECT_GT(darker, 20);  // there are shadows to get wrong
  for (int tile : {5, 7, 64}) {
    const FilmBand other = scene.render({plain}, 2, style, {}, tile);
    for (std::size_t i = 0; i < reference.pixels.size(); ++i) {
      ASSERT_EQ(other.pixels[i].r, reference.pixels[i].r) << "tile " << tile << " pixel " << i;
      ASSERT_EQ(other.pixels[i].g, reference.pixels[i].g) << "tile " << tile << " pixel " << i;
    }
  }
  const FilmBand single = scene.render({plain}, 2, style, {}, 32, Tracer::kSingle);
  int differ = 0;
  for (std::size_t i = 0; i < reference.pixels.size(); ++i)
    differ += std::abs(single.pixels[i].g - reference.pixels[i].g) > 1e-6f;
  EXPECT_LE(differ, 2);
}

}  // namespace
}  // namespace tl

namespace tl {
namespace {

// Superquadric glyphs (superquadric.h) against a brute-force search: 2 000 random rays at random
// glyphs — half from indefinite tensors (concave sections) — are marched in 20 000 steps for the
// first point inside the implicit surface. A reported hit must lie on the surface (|f − 1| tiny),
// no brute-force sample before it may be inside, and a ray the search finds inside must be hit.
TEST(SuperquadricGlyph, IntersectionAgreesWithBruteForce) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1), lam(-2, 2);
  int hits = 0, indefinite = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    Ellipsoid e = random_ellipsoid(rng);
    double l1 = lam(rng), l2 = lam(rng);
    if (trial % 2 == 1) l1 = std::abs(l1), l2 = -std::abs(l2);  // tension and compression
    if (l1 < l2) std::swap(l1, l2);
    indefinite += l1 * l2 < 0;
    e.superquadric_alpha = superquadric_alpha(l1, l2, 3);
    // From outside the box, aimed near the centre.
    const Vec3 from = e.centre + 6.0 * normalized({u(rng), u(rng), u(rng)});
    const Vec3 to = e.centre + 0.8 * Vec3{u(rng) * e.radius[0], u(rng) * e.radius[1], 0};
    const Vec3 dir = to - from;
    EllipsoidHit h;
    const bool hit = intersect(e, from, dir, 0, 10, h);
    // The frame's implicit value along the ray.
    const auto f = [&](double t) {
      const Vec3 p = from + t * dir - e.centre;
      return superquadric_implicit(dot(e.axis[0], p) / e.radius[0], dot(e.axis[1], p) / e.radius[1],
                                   dot(e.axis[2], p) / e.radius[2], e.superquadric_alpha);
    };
    double first_inside = -1;
    for (int i = 1; i <= 20000 && first_inside < 0; ++i) {
      const double t = 10.0 * i / 20000;
      if (f(t) < 0) first_inside = t;
    }
    if (first_inside >= 0) {
      ASSERT_TRUE(hit) << "trial " << trial
                       << ": missed a glyph the search entered at t = " << first_inside
                       << " (alpha " << e.superquadric_alpha << ")";
    }
    if (!hit) continue;
    ++hits;
    EXPECT_NEAR(f(h.t), 0.0, 1e-9) << "trial " << trial;
    if (first_inside >= 0) {
      EXPECT_LE(h.t, first_inside + 1e-12) << "trial " << trial;
    }
    // The normal faces the ray's origin side (the ray enters there).
    EXPECT_LT(dot(h.normal, dir), 0) << "trial " << trial;
  }
  EXPECT_GT(hits, 1000);
  EXPECT_GT(indefinite, 900);
}

// The header's example: a ray straight down meets the top of any superquadric at z = r2.
TEST(SuperquadricGlyph, TopOfThePureShearGlyph) {
  Ellipsoid e;
  e.axis[0] = {1, 0, 0}, e.axis[1] = {0, 1, 0}, e.axis[2] = {0, 0, 1};
  e.radius[0] = 2, e.radius[1] = 1, e.radius[2] = 0.5;
  e.superquadric_alpha = superquadric_alpha(1, -1, 3);
  EXPECT_EQ(e.superquadric_alpha, 3);
  EllipsoidHit h;
  ASSERT_TRUE(intersect(e, {0, 0, 5}, {0, 0, -1}, 0, 100, h));
  EXPECT_NEAR(h.t, 4.5, 1e-12);
  EXPECT_NEAR(h.normal.z, 1, 1e-12);
  // The astroid section: (0.45, 0.45) of the frame is outside it (|x|^(2/3) + |y|^(2/3) > 1)
  // though inside the ellipse, so a ray down through it misses.
  EXPECT_FALSE(intersect(e, {0.9, 0.45, 5}, {0, 0, -1}, 0, 100, h));
  Ellipsoid round = e;
  round.superquadric_alpha = 0;
  EXPECT_TRUE(intersect(round, {0.9, 0.45, 5}, {0, 0, -1}, 0, 100, h));
  // Definite and isotropic: round (α = 1); definite and anisotropic: boxy (α < 1).
  EXPECT_EQ(superquadric_alpha(1, 1, 3), 1);
  EXPECT_LT(superquadric_alpha(2, 1, 3), 0.5);
  EXPECT_EQ(superquadric_alpha(1, 0, 3), kSuperquadricMinAlpha);  // the bar both rules meet at
  EXPECT_EQ(superquadric_alpha(1, -1e-12, 3), kSuperquadricMinAlpha);
}

}  // namespace
}  // namespace tl
