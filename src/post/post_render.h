// post_render.h — rendering with post-processing (opacity, then blur, by a scalar).
//
// Post-processing needs each pixel's neighbours, so the window plus the blur's halo
// (scalar_blur.h) is rendered into memory, processed, and the window handed to the sink in
// bands like a streaming render. Because the halo covers everything a pixel depends on, a crop
// gives the same bits as the same region of the full image. Memory: the expanded window of
// FilmPixels (about 64 bytes a pixel); posters with blur are rendered in crops.
#pragma once

#include "post/scalar_blur.h"
#include "render/renderer.h"

namespace tl {

// The window (with halo, clipped to the image) that a post-processed render computes.
PixelRect post_render_window(const RenderSettings& settings, const BlurParams* blur);

// `blur` and `opacity` may be null (not applied); their weight ranges must be resolved.
void render_with_post(const RenderInputs& inputs, const RenderSettings& settings,
                      const BlurParams* blur, const OpacityParams* opacity, const BandSink& sink,
                      const TileProgress& progress = {});

}  // namespace tl
