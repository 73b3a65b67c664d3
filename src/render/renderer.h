// renderer.h — tile rendering: samples → shading → film, in bands of rows handed to a sink.
//
//   RenderInputs in{scene, field, locator, camera, layers, A};
//   render(in, settings, [&](const FilmBand& band) { exr.write_band(band); });
//
// Every pixel is a pure function of (x, y, spp, seed) and the inputs: its samples come from
// pixel_sample(), its data channels from one ray through the pixel centre, and rays are traced
// in 4 × 4 packets of pixels aligned to the full image (not to the tile or crop), all sixteen
// lanes always traced, so a pixel meets Embree in the same packet whatever the tile size,
// thread count or crop window. Tiles never share pixels and colour sums run in sample order.
// After each packet is traced its plane hits are shaded together, as one ShadingBatch
// (shading/shading_batch.h: gathered lane by lane, analysed and shaded over all lanes), with
// the bits the scalar shading gives each sample.
//
// Bands (`band_rows` rows of the window, all its columns) go through a TBB pipeline: while
// one band is handed to the sink (encoded, written) the next is rendered, and bands reach the
// sink in order, so memory is bounded by two bands whatever the image size.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <vector>

#include "field/point_locator.h"
#include "glyphs/glyph_style.h"
#include "phase/stripe_phase.h"
#include "render/camera.h"
#include "render/embree_scene.h"
#include "render/film.h"
#include "render/render_settings.h"
#include "shading/layer.h"

namespace tl {

struct RenderInputs {
  const EmbreeScene& scene;
  const TensorField2& field;
  const PointLocator& locator;
  const Camera& camera;
  const std::vector<PreparedLayer>& layers;
  double relative_shear_constant = 1.0;  // A of Eq. 1
  GlyphStyle glyph_style = {};           // for the scene's glyphs, if it has any
  // The global stripe phases of both fields, when a layer uses them (null: none solved).
  const StripePhase* phase_major = nullptr;
  const StripePhase* phase_minor = nullptr;
  // Flat line art drawn over the layers on the plane (cross glyphs; null: none).
  const LineArt* plane_art = nullptr;
};

using BandSink = std::function<void(const FilmBand&)>;
using TileProgress = std::function<void(int tiles_done, int tiles_total)>;

// Throws std::invalid_argument for impossible settings (checked before any work), Interrupted
// when `settings.cancel` is raised; the sink has then seen only complete bands.
void render(const RenderInputs& inputs, const RenderSettings& settings, const BandSink& sink,
            const TileProgress& progress = {});

// The whole window in one buffer (tests, small images).
FilmBand render_window(const RenderInputs& inputs, const RenderSettings& settings);

// The window of `settings`, or the full image when it is empty.
PixelRect effective_window(const RenderSettings& settings);

}  // namespace tl
