// render_settings.h — how to render (image size, window, samples, seed, tiles, tracer): plain
// data the scene description can hold without seeing Embree.
#pragma once

#include <atomic>
#include <cstdint>

#include "render/film.h"
#include "shading/color.h"

namespace tl {

// Embree picks its kernels (SSE2 … AVX-512) by the CPU it runs on, and they differ in what a
// ray hits: tools/bench/embree_isa_report on the default scene at 512² (262 144 rays), against
// this machine's AVX-512 kernels, AVX2 hit another triangle for 3 rays and the same one at other
// bits for 10 092, SSE2 for 111 and 100 642 (docs/determinism.md). So the device takes at most
// the AVX2 kernels by default ("max_isa=avx2"), which every CPU that runs the x86-64-v3 build has:
// the same hits on every such machine, AVX-512 or not, at 3 % of the render loop (Fig. 5a at
// 1024 px; SSE2 for all would cost 12–20 % and agree with fewer bits). film.embree_kernels
// "native" leaves the choice to Embree (its widest: faster on AVX-512, bits per CPU).
enum class EmbreeKernels { kAvx2, kNative };

enum class Tracer {
  kPackets,  // rtcIntersect16 over 4 × 4 pixel blocks (the fast path)
  kSingle,   // rtcIntersect1 per ray (the reference path)
};

struct RenderSettings {
  int width = 0, height = 0;  // the full image
  PixelRect window;           // the pixels to render (a crop); empty: the full image
  int spp = 1;
  uint64_t seed = 0;
  int tile = 32;       // tile edge in pixels: work granularity only, never changes a pixel
  int band_rows = 64;  // rows per band handed to the sink
  Tracer tracer = Tracer::kPackets;
  // False when only colour is wanted (previews, figures): no data ray through each pixel centre
  // at spp > 1 and the data channels of the film left empty; the colour is the same.
  bool data_channels = true;
  Rgba background;  // premultiplied; shows where a sample misses the domain
  // Polled before every tile; when it reads true the render stops by throwing Interrupted
  // (core/interrupt.h). Null: never.
  const std::atomic<bool>* cancel = nullptr;
};

}  // namespace tl
