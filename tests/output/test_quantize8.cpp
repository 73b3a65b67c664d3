// Quantizer8 gives the bytes of the function it tabulates: round(255 · sRGB(x)) and
// round(255 · x), compared with the direct arithmetic at and about every step, at random points
// over [0, 1] and beyond it, and for the values a clamp sends to 0 or 255.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <limits>
#include <random>

#include "output/quantize8.h"
#include "shading/color.h"

namespace tl {
namespace {

uint8_t srgb8(double x) {
  return srgb8_table()(x);
}
uint8_t linear8(double x) {
  return linear8_table()(x);
}

uint8_t direct_srgb8(double x) {
  return round_to_8_bits(linear_to_srgb(x));
}

// Every double within `ulps` of x (both sides), compared.
void expect_same_about(double x, int ulps, const char* what) {
  const auto bits = std::bit_cast<uint64_t>(x);
  for (int d = -ulps; d <= ulps; ++d) {
    if (d < 0 && bits < static_cast<uint64_t>(-d)) continue;
    const double y = std::bit_cast<double>(bits + static_cast<uint64_t>(static_cast<int64_t>(d)));
    ASSERT_EQ(srgb8(y), direct_srgb8(y)) << what << " at " << y;
    ASSERT_EQ(linear8(y), round_to_8_bits(y)) << what << " at " << y;
  }
}

TEST(Quantizer8, SrgbBytesAreTheDirectArithmetics) {
  // About every step of both functions: the linear values whose bytes are k ± ½ exactly.
  for (int k = 0; k <= 255; ++k) {
    const double v = (k + 0.5) / 255;
    const double linear = v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
    expect_same_about(linear, 2000, "an sRGB step");
    expect_same_about(v, 2000, "a linear step");
  }
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(0, 1.2);
  for (int i = 0; i < 2'000'000; ++i) {
    const double x = u(rng);
    ASSERT_EQ(srgb8(x), direct_srgb8(x)) << x;
    ASSERT_EQ(linear8(x), round_to_8_bits(x)) << x;
  }
}

TEST(Quantizer8, ClampsAsTheFunctionDoes) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  for (double x : {-kInf, -1.0, -0.0, 0.0, 1e-300, std::numeric_limits<double>::denorm_min()}) {
    EXPECT_EQ(srgb8(x), 0) << x;
    EXPECT_EQ(linear8(x), 0) << x;
  }
  for (double x : {1.0, 1.5, 1e300, kInf}) {
    EXPECT_EQ(srgb8(x), 255) << x;
    EXPECT_EQ(linear8(x), 255) << x;
  }
  EXPECT_EQ(srgb8(std::nan("")), 0);
  // By hand: 1.055 · 0.5^(1/2.4) − 0.055 = 0.735357, × 255 = 187.52; at the linear segment's end
  // 12.92 · 0.0031308 = 0.040450, × 255 = 10.31.
  EXPECT_EQ(srgb8(0.5), 188);
  EXPECT_EQ(srgb8(0.0031308), 10);
}

}  // namespace
}  // namespace tl
