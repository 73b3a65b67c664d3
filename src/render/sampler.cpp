#include "render/sampler.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace tl {

namespace {

// The hash of (seed, x, y, index) that every dimension of a sample starts from.
uint64_t sample_key(int32_t x, int32_t y, uint32_t index, uint64_t seed) {
  return sample_key(pixel_key(x, y, seed), index);
}

}  // namespace

PixelKey pixel_key(int32_t x, int32_t y, uint64_t seed) {
  uint64_t h = mix64(seed ^ 0x9e3779b97f4a7c15ull);
  h = mix64(h ^ static_cast<uint32_t>(x));
  return {mix64(h ^ (static_cast<uint64_t>(static_cast<uint32_t>(y)) << 32))};
}

double sample_1d(int32_t x, int32_t y, uint32_t index, uint32_t dimension, uint64_t seed) {
  return dimension_of(sample_key(x, y, index, seed), dimension);
}

PixelStrata pixel_strata(uint32_t spp) {
  PixelStrata s;
  s.spp = spp;
  if (spp <= 1) return s;
  s.n = static_cast<uint32_t>(std::ceil(std::sqrt(static_cast<double>(spp))));
  // With spp < n² the strata are visited in a scattered order (index·stride mod n², stride
  // coprime with n² and near the golden ratio of it), so the samples still spread over the
  // pixel instead of filling its first rows.
  const uint64_t cells = static_cast<uint64_t>(s.n) * s.n;
  s.stride = std::max<uint64_t>(1, static_cast<uint64_t>(0.618 * static_cast<double>(cells)));
  while (std::gcd(s.stride, cells) != 1) ++s.stride;
  return s;
}

SampleStratum sample_stratum(uint32_t index, const PixelStrata& strata) {
  SampleStratum s;
  s.index = index;
  if (strata.spp <= 1) return s;
  s.centre = false;
  const uint32_t n = strata.n;
  const uint64_t cells = static_cast<uint64_t>(n) * n;
  const uint64_t stratum = (static_cast<uint64_t>(index) * strata.stride) % cells;
  s.sx = static_cast<double>(stratum % n), s.sy = static_cast<double>(stratum / n);
  s.n = ExactDivisor(n);
  return s;
}

Vec2 pixel_sample(int32_t x, int32_t y, uint32_t index, const PixelStrata& strata, PixelKey key) {
  return pixel_sample(x, y, sample_stratum(index, strata), key);
}

Vec2 pixel_sample(int32_t x, int32_t y, uint32_t index, uint32_t spp, uint64_t seed) {
  return pixel_sample(x, y, index, pixel_strata(spp), pixel_key(x, y, seed));
}

}  // namespace tl
