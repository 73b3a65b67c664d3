// sampler.h — per-pixel deterministic sampling: every random number of a sample is a pure
// function of (pixel x, pixel y, sample index, dimension, seed), so a pixel comes out the same
// whoever renders it, in whatever order, with any thread count, tile size or crop window.
//
// Positions inside the pixel are stratified: spp = n² samples on an n × n grid (else the
// next square's grid, visited in a hashed order and cut at spp), each jittered within its
// stratum by hashed offsets.
#pragma once

#include <cstdint>

#include "core/exact_divisor.h"
#include "core/hash.h"
#include "field/vec.h"

namespace tl {

// A uniform number in [0, 1) from (x, y, index, dimension, seed).
double sample_1d(int32_t x, int32_t y, uint32_t index, uint32_t dimension, uint64_t seed);

// The film position of sample `index` (of `spp`) in pixel (x, y): in [x, x+1) × [y, y+1).
Vec2 pixel_sample(int32_t x, int32_t y, uint32_t index, uint32_t spp, uint64_t seed);

// The strata of `spp` samples (n × n, visited with `stride`), which depend on spp alone, and the
// hash of (x, y, seed) every sample of a pixel starts from: a renderer computes them once (per
// render, per pixel) and passes them to the overload below, the same function.
struct PixelStrata {
  uint32_t spp = 1, n = 1;
  uint64_t stride = 1;
};
struct PixelKey {
  uint64_t hash = 0;
};
PixelStrata pixel_strata(uint32_t spp);
PixelKey pixel_key(int32_t x, int32_t y, uint64_t seed);
Vec2 pixel_sample(int32_t x, int32_t y, uint32_t index, const PixelStrata& strata, PixelKey key);

// Sample `index`'s stratum, the same in every pixel: a renderer that takes sample `index` of 16
// pixels at once computes it once for all of them (its integer divisions were a third of
// pixel_sample's time), then the overload below per pixel, the same function again.
struct SampleStratum {
  uint32_t index = 0;
  bool centre = true;     // one sample per pixel: the pixel centre
  double sx = 0, sy = 0;  // the stratum's column and row
  ExactDivisor n{1.0};    // strata per side (a power of two for 1, 4, 16, 64 … spp)
};
SampleStratum sample_stratum(uint32_t index, const PixelStrata& strata);

// The hash every dimension of sample `index` of a pixel starts from, and dimension `dimension`
// of it as a uniform number in [0, 1) (53 random bits).
inline uint64_t sample_key(PixelKey pixel, uint32_t index) {
  return mix64(pixel.hash ^ index);
}
inline double dimension_of(uint64_t sample, uint32_t dimension) {
  const uint64_t h = mix64(sample ^ (static_cast<uint64_t>(dimension) << 40));
  return static_cast<double>(h >> 11) * 0x1.0p-53;
}

inline Vec2 pixel_sample(int32_t x, int32_t y, const SampleStratum& s, PixelKey key) {
  if (s.centre) return {x + 0.5, y + 0.5};  // the data channels rely on it
  const uint64_t sample = sample_key(key, s.index);
  const double jx = dimension_of(sample, 0), jy = dimension_of(sample, 1);
  return {x + s.n.divide(s.sx + jx), y + s.n.divide(s.sy + jy)};
}

}  // namespace tl
