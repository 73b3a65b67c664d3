// render_settings.h — how to render (image size, window, samples, seed, tiles, tracer): plain
// data the scene description can hold without seeing Embree.
#pragma once

#include <atomic>
#include <cstdint>

#include "render/film.h"
#include "shading/color.h"

namespace tl {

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
