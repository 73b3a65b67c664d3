// lanes.h — the vector type of the shading kernels: all 16 lanes of a ShadingBatch member in one
// value (std::experimental::fixed_size_simd<double, 16>), with the few helpers they share.
//
//   const Lanes u = load(batch.s);
//   store(select(u < 0.5, u, 1.0 - u), out);
//
// Only operations IEEE 754 rounds exactly belong here, so a lane equals the scalar result.
#pragma once

#include <experimental/simd>

#include "shading/shading_batch.h"

namespace tl {

namespace stdx = std::experimental;
using Lanes = stdx::fixed_size_simd<double, kBatchLanes>;
using LaneMask = Lanes::mask_type;

[[gnu::always_inline]] inline Lanes load(const LaneDoubles& a) {
  return Lanes(a.data(), stdx::element_aligned);
}

[[gnu::always_inline]] inline void store(const Lanes& v, LaneDoubles& a) {
  v.copy_to(a.data(), stdx::element_aligned);
}

[[gnu::always_inline]] inline LaneMask load_mask(const std::array<bool, kBatchLanes>& a) {
  return LaneMask(a.data(), stdx::element_aligned);
}

// m ? a : b, lane by lane.
[[gnu::always_inline]] inline Lanes select(const LaneMask& m, const Lanes& a, const Lanes& b) {
  Lanes r = b;
  stdx::where(m, r) = a;
  return r;
}

// std::min(a, b) and std::clamp(v, lo, hi) lane by lane, with the standard's comparisons (so a
// NaN goes where the scalar functions send it).
[[gnu::always_inline]] inline Lanes min_of(const Lanes& a, const Lanes& b) {
  return select(b < a, b, a);
}
[[gnu::always_inline]] inline Lanes clamp_to(const Lanes& v, double lo, double hi) {
  return select(v < lo, Lanes(lo), select(Lanes(hi) < v, Lanes(hi), v));
}

// std::floor lane by lane, bit for bit (−0 and NaN included): round to an integer by adding and
// subtracting 2^52 with x's sign (exact below 2^52, where doubles have no fraction bits
// left), step down where that rounded up. Written out because the library's floor for SSE2,
// which has no rounding instruction, goes element by element.
[[gnu::always_inline]] inline Lanes floor_of(const Lanes& x) {
#if defined(__SSE4_1__)
  // With a rounding instruction (x86-64-v3) the library's floor is that instruction: the same
  // bits (floor is exact), without the emulation's two copysign calls.
  return stdx::floor(x);
#else
  const Lanes big = stdx::copysign(Lanes(0x1p52), x);
  Lanes r = (x + big) - big;
  stdx::where(r > x, r) -= 1.0;
  return select(stdx::abs(x) < 0x1p52, stdx::copysign(r, x), x);
#endif
}

}  // namespace tl
