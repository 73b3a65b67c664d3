// quantize8_impl.h — Quantizer8's bisection (a template, so in a header).
#pragma once

#include <bit>
#include <cstdint>
#include <limits>

#include "core/check.h"

namespace tl {

template <typename Function>
Quantizer8::Quantizer8(Function f) : bottom_(f(0.0)), top_(f(1.0)) {
  std::array<double, 256> steps{};  // steps[k]: where f reaches k (k > f(0))
  for (int k = bottom_ + 1; k <= top_; ++k)
    steps[static_cast<std::size_t>(k)] = first_at_least(f, k);
  int k = bottom_ + 1;  // the next step not yet behind the bucket's start
  for (std::size_t i = 0; i < kBuckets; ++i) {
    const double lo = static_cast<double>(i) / kBuckets, hi = static_cast<double>(i + 1) / kBuckets;
    while (k <= top_ && steps[static_cast<std::size_t>(k)] <= lo) ++k;
    base_[i] = static_cast<uint8_t>(k - 1);
    next_[i] =
        k <= top_ ? steps[static_cast<std::size_t>(k)] : std::numeric_limits<double>::infinity();
    TL_CHECK(k + 1 > top_ || steps[static_cast<std::size_t>(k + 1)] >= hi,
             "at most one step of a quantizer in each bucket");
  }
}

template <typename Function>
double Quantizer8::first_at_least(Function f, int k) {
  constexpr double kInfinity = std::numeric_limits<double>::infinity();
  // Non-negative doubles in the order of their bit patterns: 0 … +∞.
  uint64_t lo = 0, hi = std::bit_cast<uint64_t>(kInfinity);
  if (f(kInfinity) < k) return kInfinity;
  if (f(0.0) >= k) return 0.0;
  // f(lo) < k ≤ f(hi) throughout.
  while (hi - lo > 1) {
    const uint64_t mid = lo + (hi - lo) / 2;
    (f(std::bit_cast<double>(mid)) >= k ? hi : lo) = mid;
  }
  return std::bit_cast<double>(hi);
}

}  // namespace tl
