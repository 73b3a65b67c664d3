// quantize8.h — a non-decreasing function of a double into 8 bits, as the table of its 255 steps:
// the same bytes as the function itself, for a few comparisons instead of its arithmetic.
//
// The 8-bit preview of a 20 000² poster computes round(255 · sRGB(x)) 1.2 billion times (a pow
// each: 10 % of the poster's process). The function's value changes at most 255 times on
// [0, 1]; for each k = 1 … 255 the smallest double at which it reaches k is found once by
// bisection over the bit patterns of the non-negative doubles (they are ordered as the integers
// that hold them), and [0, 1) is cut into 4096 buckets that hold at most one such step each: a
// lookup is the bucket's value at its start plus one comparison with its step (a binary search
// of the 255 steps, tried first, mispredicted its branches and cost more than the pow). Equal to
// the function for every x ≥ 0 where the function is non-decreasing on doubles (the tests
// compare it there, at and about every step); below 0 and for NaN it gives f(0).
//
//   const Quantizer8& srgb = srgb8_table();   // built once
//   uint8_t byte = srgb(linear);
#pragma once

#include <array>
#include <cstdint>

namespace tl {

class Quantizer8 {
 public:
  // `f` maps doubles ≥ 0 to 0 … 255, non-decreasing, constant from 1 on, with at most one step
  // in each of the table's buckets (slope ≤ 4096 · 255 / 255; sRGB's steepest is 3295 steps a
  // unit, at 0). Checked as the table is built.
  template <typename Function>
  explicit Quantizer8(Function f);

  uint8_t operator()(double x) const {
    if (!(x > 0)) return bottom_;  // 0, below 0 and NaN
    if (x >= 1) return top_;
    const auto i = static_cast<std::size_t>(x * kBuckets);  // exact: a power of two
    return static_cast<uint8_t>(base_[i] + (x >= next_[i]));
  }

 private:
  static constexpr std::size_t kBuckets = 4096;
  // The smallest double x ≥ 0 with f(x) ≥ k (infinity when there is none).
  template <typename Function>
  static double first_at_least(Function f, int k);

  uint8_t bottom_ = 0, top_ = 0;
  // Bucket i holds [i, i + 1) / kBuckets: f at its start, and where in it f steps up (∞: not).
  std::array<uint8_t, kBuckets> base_{};
  std::array<double, kBuckets> next_{};
};

// round(255 · v) for v in [0, 1], as the previews have always rounded (half away from zero).
uint8_t round_to_8_bits(double v);

// The tables of round_to_8_bits(linear_to_srgb(x)) (colour) and of round_to_8_bits(x)
// (alpha), built at their first use.
const Quantizer8& srgb8_table();
const Quantizer8& linear8_table();

}  // namespace tl

#include "output/quantize8_impl.h"
