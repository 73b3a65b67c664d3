#include "figure/annotation_overlay.h"

#include <cairo.h>

#include <cmath>
#include <stdexcept>

#include "figure/cairo_figure.h"

namespace tl {
namespace {

double srgb_to_linear(double v) {
  return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4);
}

}  // namespace

AnnotationOverlay::AnnotationOverlay(const FigureDoc& doc, const std::string& group,
                                     const PixelRect& window)
    : window_(window) {
  surface_ = cairo_image_surface_create(CAIRO_FORMAT_ARGB32, window.width(), window.height());
  if (cairo_surface_status(surface_) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error("cannot hold the annotations' overlay in memory");
  FigureDoc only = doc;
  only.groups.clear();
  for (const FigGroup& g : doc.groups)
    if (g.id == group) only.groups.push_back(g);
  cairo_t* cr = cairo_create(surface_);
  // The render's pixels are the page's from image_at on.
  const double s = doc.dpi / 72.0;
  cairo_scale(cr, s, s);
  cairo_translate(cr, -doc.image_at.x, -doc.image_at.y);
  draw_page_groups(cr, only);
  cairo_destroy(cr);
  cairo_surface_flush(surface_);
}

AnnotationOverlay::~AnnotationOverlay() {
  cairo_surface_destroy(surface_);
}

void AnnotationOverlay::apply(FilmBand& band) const {
  const unsigned char* data = cairo_image_surface_get_data(surface_);
  const int stride = cairo_image_surface_get_stride(surface_);
  for (int y = band.rect.y0; y < band.rect.y1; ++y) {
    const auto* row = reinterpret_cast<const uint32_t*>(
        data + static_cast<std::ptrdiff_t>(y - window_.y0) * stride);
    for (int x = band.rect.x0; x < band.rect.x1; ++x) {
      const uint32_t v = row[x - window_.x0];
      const double a = (v >> 24) / 255.0;
      if (a == 0) continue;
      // Cairo's premultiplied sRGB to straight, to linear, premultiplied again.
      const auto channel = [&](int shift) {
        return a * srgb_to_linear(((v >> shift) & 0xFF) / 255.0 / a);
      };
      FilmPixel& p = band.at(x, y);
      const double under = 1 - a;
      p.r = static_cast<float>(channel(16) + under * p.r);
      p.g = static_cast<float>(channel(8) + under * p.g);
      p.b = static_cast<float>(channel(0) + under * p.b);
      p.a = static_cast<float>(a + under * p.a);
    }
  }
}

}  // namespace tl
