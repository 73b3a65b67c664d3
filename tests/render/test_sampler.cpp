// The sampler is a pure function of (pixel, index, seed), stays inside its pixel, stratifies,
// and changes with the seed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <set>
#include <vector>

#include "core/exact_divisor.h"
#include "render/sampler.h"

namespace tl {
namespace {

TEST(Sampler, PureFunctionOfPixelIndexAndSeed) {
  for (uint32_t i = 0; i < 16; ++i) {
    const Vec2 a = pixel_sample(17, -3, i, 16, 42), b = pixel_sample(17, -3, i, 16, 42);
    EXPECT_EQ(a.x, b.x);
    EXPECT_EQ(a.y, b.y);
  }
  EXPECT_NE(pixel_sample(17, -3, 5, 16, 42).x, pixel_sample(17, -3, 5, 16, 43).x);
  EXPECT_NE(sample_1d(1, 2, 3, 0, 7), sample_1d(2, 1, 3, 0, 7));  // x and y are not symmetric
  EXPECT_NE(sample_1d(1, 2, 3, 0, 7), sample_1d(1, 2, 3, 1, 7));
}

TEST(Sampler, InsideThePixelAndStratified) {
  for (uint32_t spp : {4u, 9u, 16u, 10u}) {
    std::set<std::pair<int, int>> strata;
    const int n = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(spp))));
    for (uint32_t i = 0; i < spp; ++i) {
      const Vec2 p = pixel_sample(100, 200, i, spp, 1);
      ASSERT_GE(p.x, 100.0);
      ASSERT_LT(p.x, 101.0);
      ASSERT_GE(p.y, 200.0);
      ASSERT_LT(p.y, 201.0);
      strata.insert({static_cast<int>((p.x - 100) * n), static_cast<int>((p.y - 200) * n)});
    }
    EXPECT_EQ(strata.size(), spp) << "spp " << spp;  // no stratum used twice
  }
  const Vec2 centre = pixel_sample(3, 4, 0, 1, 99);
  EXPECT_EQ(centre.x, 3.5);
  EXPECT_EQ(centre.y, 4.5);
}

TEST(Sampler, UniformOnAverage) {
  double sum = 0, sum2 = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double u = sample_1d(i % 997, i / 997, 0, 0, 5);
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u, sum2 += u * u;
  }
  EXPECT_NEAR(sum / n, 0.5, 0.005);
  EXPECT_NEAR(sum2 / n - (sum / n) * (sum / n), 1.0 / 12, 0.002);
}

// x / d and ExactDivisor(d).divide(x) are the same double, bit for bit, for powers of two (where
// it multiplies) and for the other divisors (where it divides), zeros, subnormals, infinities
// and NaN among the x; a power of two whose reciprocal would not be normal divides.
TEST(ExactDivisor, GivesTheBitsOfTheDivision) {
  struct Case {
    double d;
    bool multiplies;
  };
  const Case cases[] = {{1, true},          {0.5, true},       {0.25, true},
                        {0.125, true},      {2, true},         {1024, true},
                        {-4, true},         {0x1p-1000, true}, {0x1p1023, false},
                        {0x1p-1030, false}, {3, false},        {1 / std::sqrt(2.0), false},
                        {0.1, false}};
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> mantissa(-1, 1);
  std::uniform_int_distribution<int> exponent(-1074, 1023);
  std::vector<double> xs = {0.0,
                            -0.0,
                            1.0,
                            -1.0,
                            0x1p-1074,
                            -0x1p-1060,
                            0x1p-1022,
                            std::numeric_limits<double>::max(),
                            std::numeric_limits<double>::infinity(),
                            -std::numeric_limits<double>::infinity(),
                            std::nan("")};
  for (int i = 0; i < 20000; ++i) xs.push_back(std::ldexp(mantissa(rng), exponent(rng)));
  for (const Case& c : cases) {
    const ExactDivisor by(c.d);
    EXPECT_EQ(by.power_of_two, c.multiplies) << c.d;
    for (const double x : xs) {
      const double want = x / c.d, got = by.divide(x);
      ASSERT_EQ(std::memcmp(&want, &got, sizeof want), 0) << x << " / " << c.d;
    }
  }
}

}  // namespace
}  // namespace tl
