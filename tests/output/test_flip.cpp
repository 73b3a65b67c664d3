// LDR-FLIP (output/flip.h) against what its paper's formulas give by hand: flat pictures have no
// features, so their FLIP is the colour term alone, computed here from published CIELAB values;
// identical pictures give 0; swapping the two, or turning both by 90°, changes nothing; a
// feature that moves is seen where it moved, and more noise is a larger difference.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "output/flip.h"

namespace tl {
namespace {

LinearRgbImage flat(int w, int h, float r, float g, float b) {
  LinearRgbImage im{w, h, {}};
  for (int i = 0; i < w * h; ++i) im.rgb.insert(im.rgb.end(), {r, g, b});
  return im;
}

// The colour term of two flat greys (or any two colours of CIELAB lab1, lab2), by the paper:
// Hunt-adjusted HyAB to the power 0.7, redistributed by p_c = 0.4, p_t = 0.95 of c_max, the
// HyAB of green and blue. CIELAB of the sRGB primaries: Lindbloom's published values (D65).
double colour_term(const double lab1[3], const double lab2[3]) {
  const auto hunt = [](const double* l, double* out) {
    out[0] = l[0], out[1] = 0.01 * l[0] * l[1], out[2] = 0.01 * l[0] * l[2];
  };
  const auto hyab = [&](const double* p, const double* q) {
    double a[3], b[3];
    hunt(p, a), hunt(q, b);
    return std::abs(a[0] - b[0]) + std::hypot(a[1] - b[1], a[2] - b[2]);
  };
  const double green[3] = {87.737, -86.185, 83.181}, blue[3] = {32.303, 79.197, -107.864};
  const double cmax = std::pow(hyab(green, blue), 0.7), e = std::pow(hyab(lab1, lab2), 0.7);
  return e < 0.4 * cmax ? 0.95 * e / (0.4 * cmax) : 0.95 + (e - 0.4 * cmax) / (0.6 * cmax) * 0.05;
}

double lightness(double y) {
  return 116 * std::cbrt(y) - 16;
}  // CIELAB L of a grey, y > 0.009

TEST(Flip, FlatPicturesGiveTheColourTermOfThePaper) {
  const double white[3] = {100, 0, 0}, black[3] = {0, 0, 0};
  const double half[3] = {lightness(0.5), 0, 0}, quarter[3] = {lightness(0.25), 0, 0};
  struct Case {
    float a, b;
    const double *la, *lb;
  };
  for (const Case& c :
       {Case{1, 0, white, black}, Case{0.5f, 0.25f, half, quarter}, Case{0.5f, 1, half, white}}) {
    const std::vector<float> e =
        flip_errors(flat(12, 9, c.a, c.a, c.a), flat(12, 9, c.b, c.b, c.b));
    const double want = colour_term(c.la, c.lb);
    for (float v : e) ASSERT_NEAR(v, want, 2e-3) << c.a << " against " << c.b;
  }
  // White against black: 0.968 by hand (HyAB 100, c_max = 203.3^0.7).
  EXPECT_NEAR(colour_term(white, black), 0.968, 1e-3);
}

TEST(Flip, IdenticalPicturesGiveZeroAndTheTwoMaySwap) {
  std::mt19937 random(7);
  std::uniform_real_distribution<float> u(0, 1);
  LinearRgbImage a{40, 30, {}}, b{40, 30, {}};
  for (int i = 0; i < 3 * 40 * 30; ++i) a.rgb.push_back(u(random)), b.rgb.push_back(u(random));
  for (float v : flip_errors(a, a)) ASSERT_EQ(v, 0.0f);
  const std::vector<float> ab = flip_errors(a, b), ba = flip_errors(b, a);
  for (std::size_t i = 0; i < ab.size(); ++i) ASSERT_FLOAT_EQ(ab[i], ba[i]) << i;
}

// A picture turned by 90° (x → y, y → W − 1 − x).
LinearRgbImage turned(const LinearRgbImage& im) {
  LinearRgbImage out{im.height, im.width, std::vector<float>(im.rgb.size())};
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x)
      for (int k = 0; k < 3; ++k)
        out.rgb[3 * (static_cast<std::size_t>(x) * out.width + (im.height - 1 - y)) + k] =
            im.rgb[3 * (static_cast<std::size_t>(y) * im.width + x) + k];
  return out;
}

// A white picture with a black vertical line at column `at`.
LinearRgbImage line(int at) {
  LinearRgbImage im = flat(48, 32, 1, 1, 1);
  for (int y = 0; y < 32; ++y)
    for (int k = 0; k < 3; ++k) im.rgb[3 * (static_cast<std::size_t>(y) * 48 + at) + k] = 0;
  return im;
}

TEST(Flip, AMovedLineIsSeenWhereItMovedAndTurnsWithThePicture) {
  const std::vector<float> e = flip_errors(line(20), line(26));
  const auto at = [&](int x, int y) { return e[static_cast<std::size_t>(y) * 48 + x]; };
  EXPECT_GT(at(20, 16), 0.5f);
  EXPECT_GT(at(26, 16), 0.5f);
  EXPECT_LT(at(2, 16), 0.05f);  // far from both lines
  EXPECT_LT(at(45, 16), 0.05f);
  // The rows and the columns are filtered in the other order: float rounding, made larger where
  // the colour term is tiny (ΔE_c^(1 − ΔE_f) is steep near 0).
  const std::vector<float> t = flip_errors(turned(line(20)), turned(line(26)));
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 48; ++x)
      ASSERT_NEAR(t[static_cast<std::size_t>(x) * 32 + (31 - y)], at(x, y), 2e-4) << x << "," << y;
}

TEST(Flip, MoreNoiseIsALargerDifference) {
  const LinearRgbImage grey = flat(32, 32, 0.3f, 0.3f, 0.3f);
  double last = 0;
  for (float amplitude : {0.02f, 0.05f, 0.15f}) {
    std::mt19937 random(3);
    std::uniform_real_distribution<float> u(-amplitude, amplitude);
    LinearRgbImage noisy = grey;
    for (float& c : noisy.rgb) c += u(random);
    double mean = 0;
    for (float v : flip_errors(grey, noisy)) mean += v;
    mean /= 32 * 32;
    EXPECT_GT(mean, last) << amplitude;
    last = mean;
  }
}

}  // namespace
}  // namespace tl
