// Each pattern's period and orientation measured on a rendered quad cell whose (s, t) is known
// (the unit square, 256 px across: η_s = η_t = 1/256, so an 8 px period is exactly 2^5 = 32
// periods per unit and no level blending happens); stripe width constancy across cell sizes
// (Eq. 3–4), eigenvalue encoding (Eq. 5), antialiasing at 1 spp against 64 spp.
#include <gtest/gtest.h>

#include "common/layers.h"

#include <cmath>
#include <numbers>
#include <vector>

#include "common/grid_field.h"
#include "pipeline/color_ranges.h"
#include "render/rect_cells_scene.h"
#include "shading/color_map.h"

namespace tl {
namespace {

using testing::as;
using testing::RectCell;
using testing::RectCellsScene;

const SymTensor2 kTensor{2, 0, 1};  // λ1 = 2 along x, λ2 = 1 along y

RectCellsScene unit_square() {
  return RectCellsScene({{0, 0, 1, 1, kTensor}}, 0, 0, 1, 1, 256);
}

// A layer of one pattern kind with an 8 px period.
template <typename Kind>
Layer layer_of() {
  Layer l = testing::layer_of<Kind>();
  as<Kind>(l).scale.period_px = 8;
  return l;
}

double luminance(const FilmPixel& p) {
  return 0.2126 * p.r + 0.7152 * p.g + 0.0722 * p.b;
}

// Pixels (x, y) and (x + dx, y + dy) equal over the image (where both exist).
// Within 1e-3 of luminance: Embree's AVX2 kernels (render/render_settings.h) place a hit within
// about 1e-5 of a pixel, so a pattern edge on a pixel boundary leaks that much into the pixel;
// a wrong period differs by a whole stripe's contrast.
bool periodic(const FilmBand& f, int dx, int dy) {
  for (int y = std::max(0, -dy); y < f.rect.y1 - std::max(0, dy); ++y)
    for (int x = std::max(0, -dx); x < f.rect.x1 - std::max(0, dx); ++x)
      if (std::abs(luminance(f.at(x, y)) - luminance(f.at(x + dx, y + dy))) > 1e-3) return false;
  return true;
}

TEST(Patterns, MinorStripesAreVerticalWithTheirPeriod) {
  Layer l = layer_of<StripeLayer>();
  as<StripeLayer>(l).direction = StripeDirection::kMinor;
  const FilmBand f = unit_square().render({l});
  EXPECT_TRUE(periodic(f, 0, 1));  // lines of constant s: vertical on screen
  EXPECT_TRUE(periodic(f, 8, 0));  // 8 px period
  EXPECT_FALSE(periodic(f, 4, 0));
}

TEST(Patterns, WeaveRepeatsEveryTwoThreadsBothWays) {
  const FilmBand f = unit_square().render({layer_of<WeaveLayer>()});
  // Plain weave: over/under alternates every lattice cell (8 px), so it repeats after 16 px
  // along either axis, and also after one cell diagonally.
  EXPECT_TRUE(periodic(f, 16, 0));
  EXPECT_TRUE(periodic(f, 0, 16));
  EXPECT_TRUE(periodic(f, 8, 8));
  EXPECT_FALSE(periodic(f, 8, 0));  // the neighbour cell has the other thread on top
  // Both thread colours appear: red (major) and blue (minor).
  int red = 0, blue = 0;
  for (const FilmPixel& p : f.pixels) red += p.r > 2 * p.b, blue += p.b > 2 * p.r;
  EXPECT_GT(red, 5000);
  EXPECT_GT(blue, 5000);
}

TEST(Patterns, TwillRibsRunDiagonally) {
  Layer l = layer_of<WeaveLayer>();
  as<WeaveLayer>(l).twill = 3;
  const FilmBand f = unit_square().render({l});
  EXPECT_TRUE(periodic(f, 24, 0));
  EXPECT_TRUE(periodic(f, 8, 8));  // (i + j) mod 3 is constant along a diagonal step
  EXPECT_FALSE(periodic(f, 8, 0));
}

TEST(Patterns, KnitStitchesRepeatAlongAndAcrossTheWales) {
  const FilmBand f = unit_square().render({layer_of<KnitLayer>()});
  // Along s (the wale, following the major field) two stitches per period, each half as tall
  // as the wale is wide; across, one wale per period.
  EXPECT_TRUE(periodic(f, 4, 0));
  EXPECT_TRUE(periodic(f, 0, 8));
  EXPECT_FALSE(periodic(f, 2, 0));
  EXPECT_FALSE(periodic(f, 0, 4));
}

TEST(Patterns, ShearLinesRunAtFortyFiveDegrees) {
  Layer l = layer_of<ShearLayer>();
  as<ShearLayer>(l).lines = ShearLines::kPlus;  // s + t = const: x − y = const on screen (y down)
  const FilmBand plus = unit_square().render({l});
  EXPECT_TRUE(periodic(plus, 1, 1));
  EXPECT_FALSE(periodic(plus, 1, -1));
  EXPECT_TRUE(periodic(plus, 8, 0));
  as<ShearLayer>(l).lines = ShearLines::kMinus;
  const FilmBand minus = unit_square().render({l});
  EXPECT_TRUE(periodic(minus, 1, -1));
  EXPECT_FALSE(periodic(minus, 1, 1));
}

TEST(Patterns, NoiseIsIsotropic) {
  const FilmBand f = unit_square().render({layer_of<NoiseLayer>()});
  // Mean squared difference at a lag of 3 px along x and along y agree within 25 %.
  double along_x = 0, along_y = 0;
  int n = 0;
  for (int y = 0; y + 3 < 256; ++y)
    for (int x = 0; x + 3 < 256; ++x, ++n) {
      const double c = luminance(f.at(x, y));
      along_x += std::pow(c - luminance(f.at(x + 3, y)), 2);
      along_y += std::pow(c - luminance(f.at(x, y + 3)), 2);
    }
  EXPECT_GT(along_x / n, 1e-4);  // it is not flat
  EXPECT_NEAR(along_x / along_y, 1.0, 0.25);
}

// Mean distance between the starts of dark runs along column x, rows [y0, y1).
double stripe_period(const FilmBand& f, int x, int y0, int y1) {
  std::vector<int> starts;
  for (int y = y0 + 1; y < y1; ++y)
    if (luminance(f.at(x, y)) < 0.5 && luminance(f.at(x, y - 1)) >= 0.5) starts.push_back(y);
  if (starts.size() < 2) return 0;
  return static_cast<double>(starts.back() - starts.front()) /
         static_cast<double>(starts.size() - 1);
}

Layer black_stripes(FrequencyMode mode) {
  Layer l = layer_of<StripeLayer>();
  as<StripeLayer>(l).scale.period_px = 10;
  as<StripeLayer>(l).scale.frequency = mode;
  as<StripeLayer>(l).color = {0, 0, 0};
  as<StripeLayer>(l).background = {1, 1, 1, 1};
  return l;
}

TEST(Frequency, StripeWidthOnScreenIsTheSameInSmallAndLargeCells) {
  // Cells 50, 200 and 400 px tall side by side; without Eq. 3 their stripes would differ 8×.
  const RectCellsScene scene({{0, 0, 1, 1, kTensor}, {1, 0, 5, 4, kTensor}, {5, 0, 13, 8, kTensor}},
                             0, 0, 13, 8, 50);
  const FilmBand f = scene.render({black_stripes(FrequencyMode::kEven)});
  int x, y_top, y_bottom;
  scene.pixel_of(0.5, 1.0, x, y_top);
  scene.pixel_of(0.5, 0.0, x, y_bottom);
  const double small = stripe_period(f, x, y_top, y_bottom);
  scene.pixel_of(3, 4, x, y_top);
  const double middle = stripe_period(f, x, y_top, y_bottom);
  scene.pixel_of(9, 8, x, y_top);
  const double large = stripe_period(f, x, y_top, y_bottom);
  ASSERT_GT(small, 0);
  EXPECT_NEAR(middle / small, 1.0, 0.1);
  EXPECT_NEAR(large / small, 1.0, 0.1);
}

TEST(Frequency, EigenvalueEncodingMakesCompressionDenser) {
  // Same size cells: compression (λ2 = −2) left, expansion (λ2 = +2) right.
  const SymTensor2 compressed{1, 0, -2}, expanded{3, 0, 2};
  const RectCellsScene scene({{0, 0, 1, 1, compressed}, {1, 0, 2, 1, expanded}}, 0, 0, 2, 1, 400);
  Layer l = black_stripes(FrequencyMode::kEigenvalue);
  as<StripeLayer>(l).scale.mapping = {1.0, 0.5};  // the figures below are for σ = 0.5
  const FilmBand f = scene.render({l});
  const double dense = stripe_period(f, 200, 0, 400), sparse = stripe_period(f, 600, 0, 400);
  ASSERT_GT(dense, 0);
  // By hand: F(λ) = 1 + 0.5 tanh(λ) scales η_t = F(λ2)/400 (Eq. 5); m = −log2(η·10) picks the
  // levels 2^⌊m⌋ and 2^(⌊m⌋+1) (Eq. 4), and the stripes a threshold at half coverage sees are
  // those of the heavier level, 2^round(m) per unit. Compressed: m = 6.27 → 64; expanded:
  // m = 4.75 → 32; so the period ratio is 2 exactly (F alone would say 2.86).
  const auto level = [](double lambda2) {
    const double eta = (1 + 0.5 * std::tanh(lambda2)) / 400;
    return std::round(-std::log2(eta * 10));
  };
  const double predicted = std::exp2(level(-2.0) - level(2.0));
  EXPECT_EQ(predicted, 2.0);
  EXPECT_NEAR(sparse / dense, predicted, 0.02 * predicted);
}

TEST(AntiAliasing, OneFilteredSampleMatchesSixtyFourSamples) {
  // Stripes 3 px apart, close to Nyquist: the analytic box filter at 1 spp against the mean of
  // 64 stratified samples.
  Layer l = black_stripes(FrequencyMode::kEven);
  as<StripeLayer>(l).scale.period_px = 3;
  const RectCellsScene scene = unit_square();
  const FilmBand one = scene.render({l}, 1), many = scene.render({l}, 64);
  double sum = 0, worst = 0;
  for (std::size_t i = 0; i < one.pixels.size(); ++i) {
    const double d = std::abs(one.pixels[i].r - many.pixels[i].r);
    sum += d, worst = std::max(worst, d);
  }
  EXPECT_LT(sum / static_cast<double>(one.pixels.size()), 0.02);
  EXPECT_LT(worst, 0.15);
}

}  // namespace
}  // namespace tl

namespace tl {
namespace {

// The "plus" shear lines over global phases whose rates differ a little (5 %) and sit between
// two Eq. 4 levels: shaded at synthetic points (phase = rate × pixel), the lines' direction in
// pixels is measured from the image's structure tensor: 45° ± 2° (the exact angle is atan of
// the rate ratio, 43.6°), one family of lines (coherence). (Separate levels per phase, as
// before, differ from the shared pair here only by the rates' 5 %: both pass; the cross-hatch
// of 27° and 63° lattices the issue measured came from cells' (s, t) of unequal extent.)
TEST(ShearLayer, LatticeIsSquareOnScreenBetweenLevels) {
  ShearLayer shear;
  shear.scale.period_px = 8;
  shear.lines = ShearLines::kPlus;
  shear.line_width = 0.3;
  shear.color = {0, 0, 0};
  shear.background = {1, 1, 1, 1};
  const double rate_s = 0.70 / 8, rate_t = 0.735 / 8;  // periods per pixel: m = 0.51 and 0.44
  constexpr int kSize = 256;
  std::vector<double> image(kSize * kSize);
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      ShadingPoint p;
      p.has_phase[0] = p.has_phase[1] = true;
      p.phase = {rate_s * (x + 0.5), rate_t * (y + 0.5)};
      p.phase_per_pixel = {rate_s, 0, 0, rate_t};
      p.eigen = eigen_decompose(SymTensor2{2, 0, 1});
      image[y * kSize + x] = shade(shear, p).r;
    }
  // Structure tensor of the central differences: the lines run across its major eigenvector.
  double jxx = 0, jxy = 0, jyy = 0;
  for (int y = 1; y + 1 < kSize; ++y)
    for (int x = 1; x + 1 < kSize; ++x) {
      const double gx = 0.5 * (image[y * kSize + x + 1] - image[y * kSize + x - 1]);
      const double gy = 0.5 * (image[(y + 1) * kSize + x] - image[(y - 1) * kSize + x]);
      jxx += gx * gx, jxy += gx * gy, jyy += gy * gy;
    }
  const double gradient_angle = 0.5 * std::atan2(2 * jxy, jxx - jyy);
  double line_angle = (gradient_angle + std::numbers::pi / 2) * 180 / std::numbers::pi;
  line_angle = std::fmod(line_angle + 180, 180);
  // The lines a + b = k run along (rate_t, −rate_s): 180° − 43.6° in image axes; the angle to
  // the eigenvector (x) folded into [0, 90].
  const double to_x = std::min(line_angle, 180 - line_angle);
  const double coherence = std::sqrt((jxx - jyy) * (jxx - jyy) + 4 * jxy * jxy) / (jxx + jyy);
  std::printf("shear lattice: lines at %.2f deg to the major eigenvector, coherence %.3f\n", to_x,
              coherence);
  EXPECT_NEAR(to_x, 45, 2);
  EXPECT_GT(coherence, 0.9);  // one family of lines, not a cross-hatch
}

}  // namespace
}  // namespace tl

namespace tl {
namespace {

// Linear RGB of an sRGB byte.
double linear(int byte) {
  const double c = byte / 255.0;
  return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
}

// Cividis hits its published stops (sRGB #00204D, #7C7B78, #FFEA46 at 0, ½, 1).
TEST(ColorMaps, CividisMatchesItsPublishedStops) {
  const Rgb lo = evaluate(ColorMap::kCividis, 0), mid = evaluate(ColorMap::kCividis, 0.5),
            hi = evaluate(ColorMap::kCividis, 1);
  EXPECT_NEAR(lo.g, linear(0x20), 1e-4);
  EXPECT_NEAR(lo.b, linear(0x4D), 1e-4);
  EXPECT_NEAR(mid.r, linear(0x7C), 1e-4);
  EXPECT_NEAR(hi.g, linear(0xEA), 1e-4);
  EXPECT_NEAR(hi.b, linear(0x46), 1e-4);
  ColorMap m;
  EXPECT_TRUE(parse_color_map("cividis", m));
  EXPECT_EQ(m, ColorMap::kCividis);
}

// Automatic ranges: the 1st to 99th area-weighted percentile (a singular spot does not stretch
// them), centred on zero for a signed scalar on a diverging map even when the field has one sign.
TEST(ColorMaps, AutomaticRangesAreRobustAndCentreSignedScalarsOnZero) {
  // λ2 = −(1 + x) on [0, 1]² (all compressive), with a spike of −10⁶ in one small spot.
  const TensorField2 f = testing::grid_field(101, {0, 0}, {1, 1}, [](Vec2 p) {
    const double spike = std::hypot(p.x - 0.5, p.y - 0.5) < 0.02 ? -1e6 : 0;
    return SymTensor2{0.5, 0, -(1 + p.x) + spike};
  });
  const ScalarRange plain = scalar_range(Scalar::kLambda2, f, 1.0, false);
  EXPECT_NEAR(plain.lo, -1.99, 0.011);  // the 1st percentile of −(1 + x), not −10⁶
  EXPECT_NEAR(plain.hi, -1.01, 0.011);
  const ScalarRange centred = scalar_range(Scalar::kLambda2, f, 1.0, true);
  EXPECT_EQ(centred.lo, -centred.hi);
  EXPECT_NEAR(centred.lo, -1.99, 0.011);
  // τ (unsigned) is never centred.
  EXPECT_GT(scalar_range(Scalar::kTau, f, 1.0, true).lo, 1.0);
}

}  // namespace
}  // namespace tl
