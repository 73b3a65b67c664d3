#include "figure/cairo_figure.h"

#include <cairo-pdf.h>
#include <cairo.h>

#include <cmath>
#include <filesystem>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/file_names.h"
#include "core/image_files.h"
#include "core/output_kinds.h"

namespace tl {
namespace {

// Cairo's colours are the output's encoded values: sRGB.
void set_color(cairo_t* cr, Rgb c) {
  cairo_set_source_rgb(cr, linear_to_srgb(clamp01(c.r)), linear_to_srgb(clamp01(c.g)),
                       linear_to_srgb(clamp01(c.b)));
}

void fill_and_stroke(cairo_t* cr, const std::optional<Rgb>& fill, const FigStroke& stroke) {
  if (fill) {
    set_color(cr, *fill);
    if (stroke.width > 0)
      cairo_fill_preserve(cr);
    else
      cairo_fill(cr);
  }
  if (stroke.width > 0) {
    set_color(cr, stroke.color);
    cairo_set_line_width(cr, stroke.width);
    if (stroke.dash > 0) cairo_set_dash(cr, &stroke.dash, 1, 0);
    cairo_stroke(cr);
    if (stroke.dash > 0) cairo_set_dash(cr, nullptr, 0, 0);
  }
  cairo_new_path(cr);
}

void draw_item(cairo_t* cr, const FigItem& item) {
  if (const auto* p = std::get_if<FigPath>(&item)) {
    if (p->points.empty()) return;
    cairo_move_to(cr, p->points[0].x, p->points[0].y);
    for (std::size_t i = 1; i < p->points.size(); ++i)
      cairo_line_to(cr, p->points[i].x, p->points[i].y);
    if (p->closed) cairo_close_path(cr);
    fill_and_stroke(cr, p->fill, p->stroke);
  } else if (const auto* c = std::get_if<FigCircle>(&item)) {
    cairo_new_sub_path(cr);
    cairo_arc(cr, c->centre.x, c->centre.y, c->radius, 0, 2 * M_PI);
    fill_and_stroke(cr, c->fill, c->stroke);
  } else if (const auto* t = std::get_if<FigText>(&item)) {
    cairo_set_font_size(cr, t->size);
    cairo_text_extents_t e;
    cairo_text_extents(cr, t->text.c_str(), &e);
    const double shift = t->align == TextAlign::kLeft     ? 0
                         : t->align == TextAlign::kCentre ? e.x_advance / 2
                                                          : e.x_advance;
    set_color(cr, t->color);
    cairo_move_to(cr, t->at.x - shift, t->at.y);
    cairo_show_text(cr, t->text.c_str());
    cairo_new_path(cr);
  } else if (const auto* g = std::get_if<FigGradient>(&item)) {
    const FigPoint a = g->top_left;
    cairo_pattern_t* pattern = g->vertical
                                   ? cairo_pattern_create_linear(a.x, a.y + g->height, a.x, a.y)
                                   : cairo_pattern_create_linear(a.x, a.y, a.x + g->width, a.y);
    for (const auto& [at, stop] : g->stops)
      cairo_pattern_add_color_stop_rgb(pattern, at, linear_to_srgb(clamp01(stop.r)),
                                       linear_to_srgb(clamp01(stop.g)),
                                       linear_to_srgb(clamp01(stop.b)));
    cairo_rectangle(cr, a.x, a.y, g->width, g->height);
    cairo_set_source(cr, pattern);
    cairo_fill(cr);
    cairo_pattern_destroy(pattern);
  }
}

void draw_group(cairo_t* cr, const FigureDoc& doc, const FigGroup& group, bool as_pdf_group) {
  cairo_save(cr);
  if (group.clip_to_image) {
    const double s = 72.0 / doc.dpi;
    cairo_rectangle(cr, doc.image_at.x, doc.image_at.y, doc.image_width * s, doc.image_height * s);
    cairo_clip(cr);
  }
  if (as_pdf_group) cairo_push_group(cr);
  for (const FigItem& item : group.items) draw_item(cr, item);
  for (const FigGroup& child : group.children) draw_group(cr, doc, child, as_pdf_group);
  if (as_pdf_group) {
    cairo_pop_group_to_source(cr);
    cairo_paint(cr);
  }
  cairo_restore(cr);
}

void draw_groups(cairo_t* cr, const FigureDoc& doc, bool as_pdf_groups) {
  cairo_select_font_face(cr, kFigureFont, CAIRO_FONT_SLANT_NORMAL, CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  for (const FigGroup& g : doc.groups) draw_group(cr, doc, g, as_pdf_groups);
}

// The page in points on `cr` (already scaled to points). `raster`: the render is copied pixel
// for pixel in device space (the page's pixels are the render's), not resampled.
void draw_page(cairo_t* cr, const FigureDoc& doc, cairo_surface_t* render, bool raster) {
  set_color(cr, doc.paper);
  cairo_paint(cr);
  cairo_save(cr);
  if (raster) {
    cairo_identity_matrix(cr);
    const double s = doc.dpi / 72.0;
    cairo_set_source_surface(cr, render, std::round(doc.image_at.x * s),
                             std::round(doc.image_at.y * s));
    cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_NEAREST);
  } else {
    cairo_translate(cr, doc.image_at.x, doc.image_at.y);
    cairo_scale(cr, 72.0 / doc.dpi, 72.0 / doc.dpi);
    cairo_set_source_surface(cr, render, 0, 0);
  }
  cairo_paint(cr);
  cairo_restore(cr);
  draw_groups(cr, doc, !raster);
}

void check(cairo_status_t status, const std::string& path, const char* what) {
  if (status != CAIRO_STATUS_SUCCESS)
    throw InputError(path, "", std::string(what) + ": " + cairo_status_to_string(status),
                     "check that the folder exists, is writable and has free space");
}

// Removes the temporary file unless committed.
struct Temporary {
  std::string name;
  bool committed = false;
  ~Temporary() {
    std::error_code ec;
    if (!committed) std::filesystem::remove(name, ec);
  }
};

}  // namespace

void draw_page_groups(cairo_t* cr, const FigureDoc& doc) {
  draw_groups(cr, doc, false);
}

int page_pixels(double points, double dpi) {
  return static_cast<int>(std::lround(points * dpi / 72.0));
}

void write_figure_pdf(const std::string& path, const FigureDoc& doc, const FigureCanvas& render,
                      const std::string& software) {
  Temporary tmp{temporary_name_keeping_extension(path)};
  cairo_surface_t* pdf = cairo_pdf_surface_create(tmp.name.c_str(), doc.width, doc.height);
  check(cairo_surface_status(pdf), path, "cannot create the PDF");
  cairo_pdf_surface_set_metadata(pdf, CAIRO_PDF_METADATA_CREATOR, software.c_str());
  if (!doc.title.empty())
    cairo_pdf_surface_set_metadata(pdf, CAIRO_PDF_METADATA_TITLE, doc.title.c_str());
  cairo_t* cr = cairo_create(pdf);
  draw_page(cr, doc, render.surface(), false);
  const cairo_status_t drawn = cairo_status(cr);
  cairo_destroy(cr);
  cairo_surface_finish(pdf);
  const cairo_status_t finished = cairo_surface_status(pdf);
  cairo_surface_destroy(pdf);
  check(drawn, path, "cannot draw the PDF");
  check(finished, path, "cannot write the PDF");
  commit_temporary(tmp.name, path);
  tmp.committed = true;
}

void write_figure_raster(const std::string& path, const FigureDoc& doc, const FigureCanvas& render,
                         const std::string& software) {
  const int w = page_pixels(doc.width, doc.dpi), h = page_pixels(doc.height, doc.dpi);
  cairo_surface_t* page = cairo_image_surface_create(CAIRO_FORMAT_RGB24, w, h);
  check(cairo_surface_status(page), path, "cannot hold the page in memory");
  cairo_t* cr = cairo_create(page);
  cairo_scale(cr, doc.dpi / 72.0, doc.dpi / 72.0);
  draw_page(cr, doc, render.surface(), true);
  cairo_destroy(cr);
  cairo_surface_flush(page);

  const bool sixteen = output_kind(path) != OutputKind::kPng;
  ImageFileSpec spec{w, h, 3, sixteen, {}};
  spec.attributes = {{"oiio:ColorSpace", std::string("sRGB")},
                     {"Software", software},
                     {"XResolution", static_cast<float>(doc.dpi)},
                     {"YResolution", static_cast<float>(doc.dpi)},
                     {"ResolutionUnit", std::string("in")}};
  if (sixteen) spec.attributes.push_back({"compression", std::string("zip")});
  Temporary tmp{temporary_name_keeping_extension(path)};
  std::string error;
  std::unique_ptr<ImageFileWriter> out =
      create_image_writer(tmp.name, tmp.name, spec, error);
  if (!out) {
    cairo_surface_destroy(page);
    throw InputError(path, "", "cannot create the page: " + error,
                     "check that the folder exists and is writable");
  }
  const unsigned char* data = cairo_image_surface_get_data(page);
  const int stride = cairo_image_surface_get_stride(page);
  std::vector<uint16_t> row(static_cast<std::size_t>(w) * 3);
  for (int y = 0; y < h && error.empty(); ++y) {
    const auto* px =
        reinterpret_cast<const uint32_t*>(data + static_cast<std::ptrdiff_t>(y) * stride);
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c)
        row[3 * static_cast<std::size_t>(x) + static_cast<std::size_t>(c)] =
            static_cast<uint16_t>((px[x] >> (16 - 8 * c)) & 0xFF) *
            257;  // to 16 bits; OIIO narrows PNG exactly
    error = out->write_rows(y, y + 1, true, row.data());
  }
  cairo_surface_destroy(page);
  if (error.empty()) error = out->close();
  if (!error.empty())
    throw InputError(path, "", "cannot write the page: " + error, "check the free disk space");
  out.reset();
  commit_temporary(tmp.name, path);
  tmp.committed = true;
}

}  // namespace tl
