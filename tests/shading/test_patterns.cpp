// Each pattern's period and orientation measured on a rendered quad cell whose (s, t) is known
// (the unit square, 256 px across: η_s = η_t = 1/256, so an 8 px period is exactly 2^5 = 32
// periods per unit and no level blending happens); stripe width constancy across cell sizes
// (Eq. 3–4), eigenvalue encoding (Eq. 5), antialiasing at 1 spp against 64 spp.
#include <gtest/gtest.h>

#include "common/layers.h"

#include <cmath>

#include "render/rect_cells_scene.h"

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
bool periodic(const FilmBand& f, int dx, int dy) {
  for (int y = std::max(0, -dy); y < f.rect.y1 - std::max(0, dy); ++y)
    for (int x = std::max(0, -dx); x < f.rect.x1 - std::max(0, dx); ++x)
      if (std::abs(luminance(f.at(x, y)) - luminance(f.at(x + dx, y + dy))) > 1e-6) return false;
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
  EXPECT_TRUE(periodic(f, 8, 0));  // along s (the wale, following the major field)
  EXPECT_TRUE(periodic(f, 0, 8));  // across
  EXPECT_FALSE(periodic(f, 4, 0));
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
  const Layer l = black_stripes(FrequencyMode::kEigenvalue);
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
