#include "figure/text_metrics.h"

#include <cairo.h>

#include "figure/figure_doc.h"

namespace tl {
namespace {

// One 1 × 1 surface for measuring: metrics do not depend on the surface.
cairo_t* measuring_context() {
  static cairo_surface_t* surface = cairo_image_surface_create(CAIRO_FORMAT_A8, 1, 1);
  static cairo_t* cr = [] {
    cairo_t* c = cairo_create(surface);
    cairo_select_font_face(c, kFigureFont, CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
    return c;
  }();
  return cr;
}

}  // namespace

double text_width_pt(const std::string& utf8, double size_pt) {
  cairo_t* cr = measuring_context();
  cairo_set_font_size(cr, size_pt);
  cairo_text_extents_t e;
  cairo_text_extents(cr, utf8.c_str(), &e);
  return e.x_advance;
}

double text_ascent_pt(double size_pt) {
  cairo_t* cr = measuring_context();
  cairo_set_font_size(cr, size_pt);
  cairo_font_extents_t e;
  cairo_font_extents(cr, &e);
  return e.ascent;
}

}  // namespace tl
