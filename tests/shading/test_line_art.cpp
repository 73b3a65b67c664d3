// Line art (line_art.h) against coverage computed by hand, the cross glyphs (cross_glyph.h) of
// the header's worked example (bar lengths from the eigenvalues, heads outward for tension and
// inward for compression, colours by sign), and the trajectories' spacing on paper.
#include <gtest/gtest.h>

#include <cmath>

#include "glyphs/cross_glyph.h"
#include "glyphs/glyph_placement.h"
#include "shading/line_art.h"
#include "shading/trajectory_layer.h"
#include "sources/builtin_field.h"

namespace tl {
namespace {

Box2 box(Vec2 lo, Vec2 hi) {
  Box2 b;
  b.add(lo), b.add(hi);
  return b;
}

const Rgb kInk{0.2, 0.4, 0.6};

bool same(const Rgb& a, const Rgb& b) {
  return a.r == b.r && a.g == b.g && a.b == b.b;
}

TEST(LineArt, ASolidLineCoversItsWidthAntialiasedOverOnePixel) {
  LineArt art;
  art.runs.push_back({{{0, 0}, {10, 0}}, kInk, 2.0});
  index_line_art(art, box({0, -1}, {10, 1}));
  const double px = 0.1;  // world per pixel: the line is 0.2 wide
  EXPECT_DOUBLE_EQ(shade_line_art(art, {5, 0}, px).a, 1.0);
  EXPECT_DOUBLE_EQ(shade_line_art(art, {5, 0.05}, px).a, 1.0);   // half a pixel inside the edge
  EXPECT_NEAR(shade_line_art(art, {5, 0.1}, px).a, 0.5, 1e-12);  // on the edge
  EXPECT_NEAR(shade_line_art(art, {5, 0.13}, px).a, 0.2, 1e-12);
  EXPECT_DOUBLE_EQ(shade_line_art(art, {5, 0.3}, px).a, 0.0);
  // Round cap: the same at distance 0.13 beyond the end.
  EXPECT_NEAR(shade_line_art(art, {10.13, 0}, px).a, 0.2, 1e-12);
  const Rgba c = shade_line_art(art, {5, 0}, px);
  EXPECT_DOUBLE_EQ(c.r, kInk.r);  // premultiplied by a coverage of 1
}

TEST(LineArt, DashesAreOnThenOffFromTheRunsStart) {
  LineArt art;
  art.dash_px = 5;  // 0.5 world at 0.1 per pixel: on [0, 0.5), off [0.5, 1), on [1, 1.5) …
  art.runs.push_back({{{0, 0}, {4, 0}}, kInk, 2.0, true});
  index_line_art(art, box({0, -1}, {4, 1}));
  EXPECT_DOUBLE_EQ(shade_line_art(art, {0.25, 0}, 0.1).a, 1.0);
  EXPECT_DOUBLE_EQ(shade_line_art(art, {0.75, 0}, 0.1).a, 0.0);  // 0.25 from either dash
  EXPECT_DOUBLE_EQ(shade_line_art(art, {1.25, 0}, 0.1).a, 1.0);
  EXPECT_NEAR(shade_line_art(art, {0.63, 0}, 0.1).a, 0.2, 1e-12);  // the dash's round cap
}

TEST(LineArt, TrianglesFillWithAnAntialiasedEdge) {
  LineArt art;
  art.triangles.push_back({{0, 0}, {1, 0}, {0, 1}, kInk});
  index_line_art(art, box({0, 0}, {1, 1}));
  EXPECT_DOUBLE_EQ(shade_line_art(art, {0.2, 0.2}, 0.01).a, 1.0);
  EXPECT_NEAR(shade_line_art(art, {0.5, 0}, 0.01).a, 0.5, 1e-12);       // on a side
  EXPECT_NEAR(shade_line_art(art, {0.5, -0.003}, 0.01).a, 0.2, 1e-12);  // outside
  EXPECT_DOUBLE_EQ(shade_line_art(art, {0.8, 0.8}, 0.01).a, 0.0);
}

TEST(CrossGlyphs, TheWorkedExample) {
  // diag(2, −1), λ_ref 2, scale 1: tension bar along x, half-length 1; compression along y, 0.5.
  GlyphPlacementParams params;
  params.eigenvalue_radii = true;
  params.mapping.lambda_ref = 2;
  const Ellipsoid g = tensor_ellipsoid({0, 0}, SymTensor2{2, 0, -1}, params, 1.0, 0);
  ASSERT_NEAR(g.radius[0], 1.0, 1e-12);
  ASSERT_NEAR(g.radius[1], 0.5, 1e-12);
  CrossGlyphStyle style;
  const LineArt art = cross_glyph_art({g}, style, 0.01);
  ASSERT_EQ(art.runs.size(), 2u);
  ASSERT_EQ(art.triangles.size(), 4u);
  for (const ArtTriangle& t : art.triangles) {
    const bool tension = t.group == kCrossTension;
    EXPECT_TRUE(same(t.color, tension ? style.tension_color : style.compression_color));
    // The tip is the vertex off the base's line: outward for tension, inward for compression.
    const double tip = length(t.a), base = length(0.5 * (t.b + t.c));
    const double end = tension ? 1.0 : 0.5;
    if (tension) {
      EXPECT_NEAR(tip, end, 1e-12);
      EXPECT_LT(base, tip);
      EXPECT_NEAR(std::abs(t.a.y), 0, 1e-12);  // along x
    } else {
      EXPECT_NEAR(base, end, 1e-12);
      EXPECT_LT(tip, base);
      EXPECT_NEAR(std::abs(t.a.x), 0, 1e-12);  // along y
    }
  }
  for (const ArtRun& r : art.runs)
    EXPECT_TRUE(
        same(r.color, r.group == kCrossTension ? style.tension_color : style.compression_color));
}

}  // namespace
}  // namespace tl

namespace tl {
namespace {

// separation_mm is a length on paper: at twice the film's width (the domain twice as many
// pixels) the lines are twice as dense in the field; separation, a fraction of the domain, is
// the same at every size.
TEST(TrajectoryLayer, SeparationOnPaperScalesWithTheFilm) {
  BuiltinField b;
  b.resolution = "33";
  const TensorField2 field = make_builtin_field(b);
  const Segmentation seg = segment_field(field);
  TrajectoryLayer layer;
  layer.separation_mm = 5, layer.dpi = 300;  // 59.06 px
  const PointLocator locator(field.mesh);
  const auto narrow = prepare_trajectories(layer, field, locator, seg, 1000);
  const auto wide = prepare_trajectories(layer, field, locator, seg, 2000);
  const double width = bounding_box(field.mesh.points).longer_side();
  EXPECT_NEAR(narrow->separation, width * 5 / 25.4 * 300 / 1000, 1e-12);
  EXPECT_NEAR(narrow->separation / wide->separation, 2.0, 1e-12);
  EXPECT_GT(wide->art.runs.size(), narrow->art.runs.size());
  TrajectoryLayer fraction;
  fraction.separation = 0.05;
  EXPECT_EQ(prepare_trajectories(fraction, field, locator, seg, 1000)->separation,
            prepare_trajectories(fraction, field, locator, seg, 2000)->separation);
}

}  // namespace
}  // namespace tl
