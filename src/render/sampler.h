// sampler.h — per-pixel deterministic sampling: every random number of a sample is a pure
// function of (pixel x, pixel y, sample index, dimension, seed), so a pixel comes out the same
// whoever renders it, in whatever order, with any thread count, tile size or crop window.
//
// Positions inside the pixel are stratified: spp = n² samples on an n × n grid (else the
// next square's grid, visited in a hashed order and cut at spp), each jittered within its
// stratum by hashed offsets.
#pragma once

#include <cstdint>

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

}  // namespace tl
