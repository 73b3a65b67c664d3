#include "post/post_render.h"

#include <algorithm>

namespace tl {

PixelRect post_render_window(const RenderSettings& settings, const BlurParams* blur) {
  const int halo = blur ? halo_px(*blur) : 0;
  const PixelRect w = effective_window(settings);
  return {std::max(0, w.x0 - halo), std::max(0, w.y0 - halo), std::min(settings.width, w.x1 + halo),
          std::min(settings.height, w.y1 + halo)};
}

void render_with_post(const RenderInputs& inputs, const RenderSettings& settings,
                      const BlurParams* blur, const OpacityParams* opacity, const BandSink& sink,
                      const TileProgress& progress) {
  const PixelRect w = effective_window(settings);
  RenderSettings expanded = settings;
  expanded.window = post_render_window(settings, blur);
  FilmBand film;
  film.rect = expanded.window;
  film.pixels.resize(static_cast<std::size_t>(film.rect.width()) *
                     static_cast<std::size_t>(film.rect.height()));
  render(
      inputs, expanded,
      [&](const FilmBand& band) {
        for (int y = band.rect.y0; y < band.rect.y1; ++y)
          std::copy_n(&band.at(band.rect.x0, y), band.rect.width(), &film.at(film.rect.x0, y));
      },
      progress);
  if (opacity) opacity_by_scalar(film, *opacity);
  if (blur) blur_by_scalar(film, *blur, settings.width, settings.height);
  for (int y0 = w.y0; y0 < w.y1; y0 += settings.band_rows) {
    FilmBand band;
    band.rect = {w.x0, y0, w.x1, std::min(w.y1, y0 + settings.band_rows)};
    band.pixels.reserve(static_cast<std::size_t>(band.rect.width()) *
                        static_cast<std::size_t>(band.rect.height()));
    for (int y = band.rect.y0; y < band.rect.y1; ++y)
      band.pixels.insert(band.pixels.end(), &film.at(w.x0, y), &film.at(w.x0, y) + w.width());
    sink(band);
  }
}

}  // namespace tl
