// exact_divisor.h — x / d for one d used many times, as x · (1/d) where that is exact.
//
//   const ExactDivisor by(0.5);
//   by.divide(3.0);   // 6.0: a multiplication, since 1/0.5 = 2 is exact
//
// Where d is a power of two (and both d and 1/d are normal numbers), 1/d is exact and x · (1/d)
// rounds the same real number as x / d: the same bits for every x (zeros, subnormals, infinities
// and NaN included), for a multiplication instead of a division (a division costs several
// multiplications' time and throughput). Any other d divides. The renderer divides by the sample
// footprint and the sampler by the strata per side this way.
#pragma once

#include <cmath>

namespace tl {

struct ExactDivisor {
  double divisor = 1, reciprocal = 1;
  bool power_of_two = true;

  explicit ExactDivisor(double d) : divisor(d), reciprocal(1 / d) {
    // Both normal, so flush-to-zero modes (the renderer's) treat them alike too.
    int exponent = 0;
    power_of_two =
        std::isnormal(d) && std::isnormal(reciprocal) && std::frexp(std::abs(d), &exponent) == 0.5;
  }
  double divide(double x) const { return power_of_two ? x * reciprocal : x / divisor; }
};

}  // namespace tl
