// Figures: round tick values worked by hand, the scale bar's length rule, the page layout
// (whole pixels, ticks where their values sit on the bar), and a prepared scene's figure
// content: colour bars with the layers' resolved ranges, the overlay projected through the
// camera onto the very pixels its rays come from, one mark per degenerate point.
#include <gtest/gtest.h>

#include <cmath>

#include "figure/figure_layout.h"
#include "figure/text_metrics.h"
#include "figure/ticks.h"
#include "pipeline/color_ranges.h"
#include "pipeline/figure_outputs.h"
#include "render/render_fixture.h"
#include "shading/stripe_layer.h"

namespace tl {
namespace {

TEST(Ticks, WorkedExamples) {
  const Ticks a = nice_ticks(0, 0.87);  // raw step 0.2175 → 0.2
  EXPECT_EQ(a.step, 0.2);
  ASSERT_EQ(a.values.size(), 5u);
  EXPECT_NEAR(a.values[4], 0.8, 1e-15);
  EXPECT_EQ(a.decimals, 1);
  EXPECT_EQ(tick_label(a.values[3], a), "0.6");
  const Ticks b = nice_ticks(-3.2, 3.2);  // raw 1.6 → 2: −2, 0, 2 (zero among them)
  EXPECT_EQ(b.values, (std::vector<double>{-2, 0, 2}));
  EXPECT_EQ(tick_label(-2, b), "\u22122");  // a real minus sign
  EXPECT_EQ(tick_label(0, b), "0");
  const Ticks c = nice_ticks(1e6, 5e6);  // Pa: 1 to 5 × 10⁶
  EXPECT_EQ(c.values.size(), 5u);
  EXPECT_EQ(tick_label(c.values[1], c), "2×10⁶");
  const Ticks d = nice_ticks(0.31, 0.33);  // a narrow range still gets two ticks or more
  EXPECT_GE(d.values.size(), 2u);
  for (double v : d.values) EXPECT_TRUE(v >= 0.31 - 1e-12 && v <= 0.33 + 1e-12) << v;
  EXPECT_EQ(nice_ticks(1, 1).values, (std::vector<double>{1}));
}

TEST(Ticks, NiceNumbers) {
  EXPECT_EQ(nice_number(0.0174, true), 0.02);
  EXPECT_EQ(nice_number(34, true), 50);
  EXPECT_EQ(nice_number(34, false), 50);
  EXPECT_EQ(nice_number(12, false), 20);
  EXPECT_EQ(nice_number(12, true), 10);
  EXPECT_EQ(scale_bar_length(0.3), 0.2);
  EXPECT_EQ(scale_bar_length(7), 5);
  EXPECT_EQ(scale_bar_length(1), 1);
  EXPECT_NEAR(scale_bar_length(0.049), 0.02, 1e-15);
}

FigureContent one_bar(double lo, double hi) {
  FigureContent c;
  c.image_width = 1024, c.image_height = 512, c.dpi = 300;
  c.color_bars = {{"major eigenvalue λ₁ (MPa)", lo, hi, ColorMap::kCoolWarm}};
  c.scale_bar = ScaleBarSpec{0.01, "mm"};  // 10.24 mm across: a 2 mm bar
  return c;
}

const FigGroup* find_group(const FigGroup& g, const std::string& id) {
  if (g.id == id) return &g;
  for (const FigGroup& child : g.children)
    if (const FigGroup* f = find_group(child, id)) return f;
  return nullptr;
}
const FigGroup* find_group(const FigureDoc& d, const std::string& id) {
  for (const FigGroup& g : d.groups)
    if (const FigGroup* f = find_group(g, id)) return f;
  return nullptr;
}

TEST(FigureLayout, MarginRightKeepsTheRenderAndAddsWholePixels) {
  const FigureDoc doc = layout_figure(one_bar(-30, 50), AnnotationsDesc{});
  EXPECT_EQ(doc.image_at.x, 0);
  EXPECT_NEAR(doc.image_width * 72.0 / doc.dpi, 245.76, 1e-12);
  EXPECT_GT(doc.width, 245.76 + 16);  // the column and its two gaps
  const double px = doc.width * doc.dpi / 72;
  EXPECT_NEAR(px, std::round(px), 1e-6);
  EXPECT_NEAR(doc.height, 122.88, 1e-9);  // the column fits beside the render
}

TEST(FigureLayout, TickLabelsSitWhereTheirValuesAreOnTheBar) {
  const FigureDoc doc = layout_figure(one_bar(-30, 50), AnnotationsDesc{});
  const FigGroup* bar = find_group(doc, "color-bar-1");
  ASSERT_NE(bar, nullptr);
  const FigGradient* gradient = nullptr;
  std::vector<const FigText*> labels;
  for (const FigItem& item : bar->items) {
    if (const auto* g = std::get_if<FigGradient>(&item)) gradient = g;
    if (const auto* t = std::get_if<FigText>(&item)) labels.push_back(t);
  }
  ASSERT_NE(gradient, nullptr);
  EXPECT_TRUE(gradient->vertical);
  // Ticks of [−30, 50]: step 20 → −20, 0, 20, 40 (the title is the first text).
  ASSERT_EQ(labels.size(), 5u);
  EXPECT_EQ(labels[0]->text, "major eigenvalue λ₁ (MPa)");
  const std::vector<std::pair<std::string, double>> expected{
      {"\u221220", -20}, {"0", 0}, {"20", 20}, {"40", 40}};
  for (std::size_t i = 0; i < expected.size(); ++i) {
    EXPECT_EQ(labels[i + 1]->text, expected[i].first);
    // The value's height on the bar, from its bottom (−30) to its top (50); the label's
    // baseline is 0.35 em below its tick.
    const double f = (expected[i].second + 30) / 80;
    const double y = gradient->top_left.y + gradient->height * (1 - f);
    EXPECT_NEAR(labels[i + 1]->at.y - 0.35 * 8, y, 1e-9) << expected[i].first;
  }
  // Zero is marked across the bar for a signed range.
  int across = 0;
  for (const FigItem& item : bar->items)
    if (const auto* p = std::get_if<FigPath>(&item))
      if (p->points.size() == 2 && p->points[0].x == gradient->top_left.x &&
          std::abs(p->points[0].y - (gradient->top_left.y + gradient->height * (1 - 30.0 / 80))) <
              1e-9)
        ++across;
  EXPECT_EQ(across, 1);
}

// A narrow page's horizontal bar over [0.77, 1.32] (the Python example's τ_R): five ticks of
// step 0.1 put their labels on top of each other ("0.80.91.01.1…" on the page); the layout
// takes fewer so that neighbours keep half an em between them.
TEST(FigureLayout, HorizontalTickLabelsDoNotTouch) {
  FigureContent c = one_bar(0.77, 1.32);
  c.image_width = c.image_height = 768;
  AnnotationsDesc a;
  a.placement = AnnotationPlacement::kMarginBottom;
  const FigureDoc doc = layout_figure(c, a);
  const FigGroup* bar = find_group(doc, "color-bar-1");
  ASSERT_NE(bar, nullptr);
  std::vector<const FigText*> labels;
  for (const FigItem& item : bar->items)
    if (const auto* t = std::get_if<FigText>(&item)) labels.push_back(t);
  ASSERT_GE(labels.size(), 3u);  // the title and at least two ticks
  for (std::size_t i = 2; i < labels.size(); ++i) {
    const double gap = (labels[i]->at.x - 0.5 * text_width_pt(labels[i]->text, 8)) -
                       (labels[i - 1]->at.x + 0.5 * text_width_pt(labels[i - 1]->text, 8));
    EXPECT_GE(gap, 0.5 * 8 - 1e-9) << labels[i - 1]->text << " and " << labels[i]->text;
  }
}

TEST(FigureLayout, ScaleBarIsItsLengthOnThePage) {
  const FigureDoc doc = layout_figure(one_bar(0, 1), AnnotationsDesc{});
  const FigGroup* bar = find_group(doc, "scale-bar");
  ASSERT_NE(bar, nullptr);
  const FigText* label = nullptr;
  const FigPath* rect = nullptr;
  for (const FigItem& item : bar->items) {
    if (const auto* t = std::get_if<FigText>(&item)) label = t;
    if (const auto* p = std::get_if<FigPath>(&item)) rect = p;
  }
  ASSERT_TRUE(label && rect);
  // 10.24 mm across the render: at most a quarter, 2.56 mm, and at most the column's width (the
  // colour bar's title, about 110 pt = 4.6 mm): the bar is 2 mm, 200 pixels, 48 pt at 300 dpi.
  EXPECT_EQ(label->text, "2 mm");
  EXPECT_NEAR(rect->points[1].x - rect->points[0].x, 48, 1e-9);
}

TEST(FigureLayout, InsidePlacementKeepsThePageAndNoAnnotationsMeansNoLegends) {
  AnnotationsDesc inside;
  inside.placement = AnnotationPlacement::kInsideBottomRight;
  const FigureDoc a = layout_figure(one_bar(0, 1), inside);
  EXPECT_NEAR(a.width, 245.76, 1e-9);
  EXPECT_NEAR(a.height, 122.88, 1e-9);
  ASSERT_NE(find_group(a, "annotations"), nullptr);
  const FigureDoc none = layout_figure(one_bar(0, 1), std::nullopt);
  EXPECT_NEAR(none.width, 245.76, 1e-9);
  EXPECT_EQ(find_group(none, "annotations"), nullptr);
}

// Issue 33, item 5: colours that show one quantity share one automatic range — Fig. 6a's major
// stripes by λ1 and minor stripes by λ2 on the union of their ranges (so where λ1 = λ2 both
// stripe sets have one colour), said by one colour bar; τR beside them keeps its own.
TEST(FigureContent, EigenvalueColoursShareOneRangeAndOneBar) {
  SceneDesc d = testing::small_scene_desc();
  d.field.builtin.load = "one-point";  // compressive: λ1 and λ2 have different ranges
  const auto stripes = [](StripeDirection direction, Scalar scalar) {
    StripeLayer s;
    s.direction = direction;
    s.color.by_scalar = ScalarColorLayer{scalar, ColorMap::kCoolWarm, true, 0, 1};
    Layer l;
    l.kind = s;
    return l;
  };
  Layer shear;
  shear.kind = ScalarColorLayer{Scalar::kTauR, ColorMap::kBlueRed, true, 0, 1};
  d.layers = {shear, stripes(StripeDirection::kMajor, Scalar::kLambda1),
              stripes(StripeDirection::kMinor, Scalar::kLambda2)};
  d.annotations = AnnotationsDesc{};
  StageResults stages;
  stages.field = make_builtin_field(d.field.builtin);
  stages.segmentation = segment_field(stages.field, d.segmentation);
  stages.cells = build_cell_geometry(stages.field, stages.segmentation, d.cells);
  const ScalarRange l1 = scalar_range(Scalar::kLambda1, stages.field, 1, true);
  const ScalarRange l2 = scalar_range(Scalar::kLambda2, stages.field, 1, true);
  ASSERT_NE(l1.hi, l2.hi);  // apart, each on its own
  const std::unique_ptr<PreparedScene> p = assemble_scene(d, std::move(stages));
  const auto range = [&](std::size_t k) {
    const auto& c = *std::get<StripeLayer>(p->layers[k].layer.kind).color.by_scalar;
    return std::pair{c.lo, c.hi};
  };
  EXPECT_EQ(range(1), range(2));
  EXPECT_EQ(range(1), (std::pair{std::min(l1.lo, l2.lo), std::max(l1.hi, l2.hi)}));
  const auto& tau_r = std::get<ScalarColorLayer>(p->layers[0].layer.kind);
  EXPECT_LE(tau_r.hi, 10);  // not joined with the eigenvalues
  const FigureContent c = figure_content(*p);
  ASSERT_EQ(c.color_bars.size(), 2u);
  EXPECT_EQ(c.color_bars[1].title, "eigenvalues λ₁, λ₂, one range");
  EXPECT_EQ(c.color_bars[1].hi, range(1).second);
}

TEST(FigureContent, BarsHaveTheResolvedRangesAndTheOverlayHitsItsOwnPixels) {
  SceneDesc d = testing::small_scene_desc();
  Layer color;
  color.kind = ScalarColorLayer{Scalar::kTauR, ColorMap::kBlueRed, true, 0, 1};
  Layer topology;
  topology.kind = TopologyLayer{};
  d.layers = {color, topology};
  d.annotations = AnnotationsDesc{};
  d.glyphs = GlyphsDesc{};
  d.field.length_unit = "m";
  StageResults stages;
  stages.field = make_builtin_field(d.field.builtin);
  stages.segmentation = segment_field(stages.field, d.segmentation);
  stages.cells = build_cell_geometry(stages.field, stages.segmentation, d.cells);
  const std::unique_ptr<PreparedScene> p = assemble_scene(d, std::move(stages));
  const FigureContent c = figure_content(*p);

  ASSERT_EQ(c.color_bars.size(), 2u);  // the colour layer's, then the glyphs'
  EXPECT_EQ(c.color_bars[1].map, ColorMap::kLightDarkBlue);
  EXPECT_EQ(c.color_bars[1].hi, p->glyph_style.color.hi);
  const auto& resolved = std::get<ScalarColorLayer>(p->layers[0].layer.kind);
  EXPECT_EQ(c.color_bars[0].lo, resolved.lo);
  EXPECT_EQ(c.color_bars[0].hi, resolved.hi);
  EXPECT_LT(resolved.lo, resolved.hi);
  ASSERT_TRUE(c.scale_bar);
  EXPECT_NEAR(c.scale_bar->world_per_pixel, testing::SmallScene::kViewWidth / d.film.width, 1e-12);

  // Every separatrix point, projected, is the pixel position whose camera ray starts above it.
  int checked = 0, wedges = 0, trisectors = 0;
  for (const FigGroup& g : c.overlay) {
    if (g.id == "wedges") wedges = static_cast<int>(g.items.size());
    if (g.id == "trisectors") trisectors = static_cast<int>(g.items.size());
  }
  for (const FigGroup& g : c.overlay) {
    if (g.id != "major-separatrices") continue;
    std::size_t line = 0;
    for (const SegLine& l : p->stages.segmentation.lines) {
      if (l.origin != LineOrigin::kSeparatrix || l.field != EigenField::kMajor ||
          l.points.size() < 2)
        continue;
      const auto& path = std::get<FigPath>(g.items.at(line++));
      ASSERT_EQ(path.points.size(), l.points.size());
      for (std::size_t i = 0; i < l.points.size(); i += 7) {
        const RayWithDifferentials r = p->camera.generate(path.points[i].x, path.points[i].y);
        EXPECT_NEAR(r.ray.origin.x, l.points[i].x, 1e-9);
        EXPECT_NEAR(r.ray.origin.y, l.points[i].y, 1e-9);
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 10);
  int expected_wedges = 0, expected_trisectors = 0;
  for (const DegeneratePoint& q : p->stages.segmentation.degenerate.points)
    (q.index2 > 0 ? expected_wedges : q.index2 < 0 ? expected_trisectors : checked) += 1;
  EXPECT_EQ(wedges, expected_wedges);
  EXPECT_EQ(trisectors, expected_trisectors);
  EXPECT_GT(wedges + trisectors, 0);
  // The glyph key: radii scale·F(±λref) with F(λ) = a + σ·tanh(λ/λref) (Eq. 2; a = 1,
  // σ = 0.8): 1.6093 and 0.3907 units of F, in points at the figure's scale.
  ASSERT_TRUE(c.glyph_legend);
  ASSERT_GT(p->glyph_scale, 0);
  const double pt = p->glyph_scale / c.scale_bar->world_per_pixel * 72.0 / c.dpi;
  ASSERT_EQ(c.glyph_legend->samples.size(), 3u);
  EXPECT_NEAR(c.glyph_legend->samples[0].major_pt, pt * (1 + 0.8 * std::tanh(1.0)), 1e-9);
  EXPECT_NEAR(c.glyph_legend->samples[1].minor_pt, pt * (1 - 0.8 * std::tanh(1.0)), 1e-9);
  EXPECT_NEAR(c.glyph_legend->samples[2].major_pt, pt * (1 - 0.8 * std::tanh(1.0)), 1e-9);
  // The legend lists what the overlay draws.
  std::vector<std::string> labels;
  for (const LegendEntry& e : c.topology_legend) labels.push_back(e.label);
  EXPECT_NE(std::find(labels.begin(), labels.end(), "major separatrix"), labels.end());
}

TEST(TextMetrics, WiderTextIsWiderAndScalesWithTheSize) {
  EXPECT_GT(text_width_pt("0.8", 8), 0);
  EXPECT_GT(text_width_pt("relative shear", 8), text_width_pt("0.8", 8));
  EXPECT_NEAR(text_width_pt("relative shear", 16), 2 * text_width_pt("relative shear", 8), 0.05);
}

}  // namespace
}  // namespace tl
