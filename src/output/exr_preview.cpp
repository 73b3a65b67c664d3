#include "output/exr_preview.h"

#include <algorithm>

#include "output/exr_reader.h"
#include "output/preview_writer.h"

namespace tl {

void write_preview_of_exr(const std::string& exr, const std::string& preview,
                          const std::string& software) {
  ExrReader in(exr);
  const ExrHeader& h = in.header();
  PreviewWriter out(preview, h.window, software, h.dpi, h.render_identity);
  const int rows = std::max(1, h.tile_size);
  FilmBand band;
  for (int y = h.window.y0; y < h.window.y1; y += rows) {
    band.rect = {h.window.x0, y, h.window.x1, std::min(h.window.y1, y + rows)};
    in.read_band(band);
    out.write_band(band);
  }
  out.commit();
}

}  // namespace tl
