#include "figure/figure_canvas.h"

#include <cairo.h>

#include <cmath>
#include <cstring>
#include <stdexcept>

namespace tl {

FigureCanvas::FigureCanvas(const PixelRect& window, Rgb paper) : window_(window), paper_(paper) {
  surface_ = cairo_image_surface_create(CAIRO_FORMAT_RGB24, window.width(), window.height());
  if (cairo_surface_status(surface_) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error("cannot hold a figure of " + std::to_string(window.width()) + "x" +
                             std::to_string(window.height()) + " pixels in memory");
}

FigureCanvas::~FigureCanvas() {
  cairo_surface_destroy(surface_);
}

void FigureCanvas::write_band(const FilmBand& band) {
  cairo_surface_flush(surface_);
  unsigned char* data = cairo_image_surface_get_data(surface_);
  const int stride = cairo_image_surface_get_stride(surface_);
  const auto byte = [](double linear) {
    return static_cast<uint32_t>(std::lround(255.0 * linear_to_srgb(clamp01(linear))));
  };
  for (int y = band.rect.y0; y < band.rect.y1; ++y) {
    auto* row =
        reinterpret_cast<uint32_t*>(data + static_cast<std::ptrdiff_t>(y - window_.y0) * stride);
    for (int x = band.rect.x0; x < band.rect.x1; ++x) {
      const FilmPixel& p = band.at(x, y);
      const double under = 1 - clamp01(p.a);  // premultiplied colour over the paper
      row[x - window_.x0] = byte(p.r + under * paper_.r) << 16 | byte(p.g + under * paper_.g) << 8 |
                            byte(p.b + under * paper_.b);
    }
  }
  cairo_surface_mark_dirty(surface_);
}

}  // namespace tl
