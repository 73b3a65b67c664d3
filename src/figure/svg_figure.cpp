#include "figure/svg_figure.h"

#include <cairo.h>
#include <fmt/core.h>

#include <cmath>
#include <ostream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/xml_escape.h"

namespace tl {
namespace {

std::string hex(Rgb c) {  // sRGB-encoded, as SVG colours are
  const auto byte = [](double v) {
    return static_cast<int>(std::lround(255 * linear_to_srgb(clamp01(v))));
  };
  return fmt::format("#{:02x}{:02x}{:02x}", byte(c.r), byte(c.g), byte(c.b));
}

std::string num(double v) {
  return fmt::format("{:.3f}", v);
}

std::string paint(const std::optional<Rgb>& fill, const FigStroke& stroke) {
  std::string s = " fill=\"" + (fill ? hex(*fill) : std::string("none")) + "\"";
  if (stroke.width > 0)
    s += " stroke=\"" + hex(stroke.color) + "\" stroke-width=\"" + num(stroke.width) + "\"";
  if (stroke.width > 0 && stroke.dash > 0) s += " stroke-dasharray=\"" + num(stroke.dash) + "\"";
  return s;
}

// Base64 to a stream, three bytes at a time, carrying the remainder between calls.
class Base64Writer {
 public:
  explicit Base64Writer(std::ostream& out) : out_(out) {}
  void write(const unsigned char* data, unsigned int n) {
    for (unsigned int i = 0; i < n; ++i) {
      pending_[count_++] = data[i];
      if (count_ == 3) emit(3);
    }
  }
  void finish() {
    if (count_ > 0) emit(count_);
  }

 private:
  void emit(int n) {
    static const char* a = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    if (n < 3) pending_[2] = 0;
    if (n < 2) pending_[1] = 0;
    const unsigned v = pending_[0] << 16 | pending_[1] << 8 | pending_[2];
    char q[4] = {a[v >> 18 & 63], a[v >> 12 & 63], n > 1 ? a[v >> 6 & 63] : '=',
                 n > 2 ? a[v & 63] : '='};
    out_.write(q, 4);
    count_ = 0;
  }
  std::ostream& out_;
  unsigned char pending_[3] = {0, 0, 0};
  int count_ = 0;
};

cairo_status_t png_chunk(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<Base64Writer*>(closure)->write(data, length);
  return CAIRO_STATUS_SUCCESS;
}

void write_item(std::ostream& o, const FigItem& item, int& gradients, const std::string& group) {
  if (const auto* p = std::get_if<FigPath>(&item)) {
    if (p->points.empty()) return;
    o << "<path d=\"M" << num(p->points[0].x) << ' ' << num(p->points[0].y);
    for (std::size_t i = 1; i < p->points.size(); ++i)
      o << " L" << num(p->points[i].x) << ' ' << num(p->points[i].y);
    if (p->closed) o << " Z";
    o << '"' << paint(p->fill, p->stroke) << "/>\n";
  } else if (const auto* c = std::get_if<FigCircle>(&item)) {
    o << "<circle cx=\"" << num(c->centre.x) << "\" cy=\"" << num(c->centre.y) << "\" r=\""
      << num(c->radius) << '"' << paint(c->fill, c->stroke) << "/>\n";
  } else if (const auto* t = std::get_if<FigText>(&item)) {
    const char* anchor = t->align == TextAlign::kLeft     ? "start"
                         : t->align == TextAlign::kCentre ? "middle"
                                                          : "end";
    o << "<text x=\"" << num(t->at.x) << "\" y=\"" << num(t->at.y) << "\" font-size=\""
      << num(t->size) << "\" text-anchor=\"" << anchor << "\" fill=\"" << hex(t->color) << "\">"
      << xml_escaped(t->text) << "</text>\n";
  } else if (const auto* g = std::get_if<FigGradient>(&item)) {
    const std::string id = fmt::format("{}-gradient-{}", group, gradients++);
    const FigPoint a = g->top_left;
    o << "<defs><linearGradient id=\"" << id << "\" gradientUnits=\"userSpaceOnUse\"";
    if (g->vertical)
      o << " x1=\"0\" y1=\"" << num(a.y + g->height) << "\" x2=\"0\" y2=\"" << num(a.y) << '"';
    else
      o << " x1=\"" << num(a.x) << "\" y1=\"0\" x2=\"" << num(a.x + g->width) << "\" y2=\"0\"";
    o << ">\n";
    for (const auto& [at, stop] : g->stops)
      o << "<stop offset=\"" << num(at) << "\" stop-color=\"" << hex(stop) << "\"/>\n";
    o << "</linearGradient></defs>\n";
    o << "<rect x=\"" << num(a.x) << "\" y=\"" << num(a.y) << "\" width=\"" << num(g->width)
      << "\" height=\"" << num(g->height) << "\" fill=\"url(#" << id << ")\"/>\n";
  }
}

void write_group(std::ostream& o, const FigGroup& g) {
  o << "<g id=\"" << xml_escaped(g.id) << '"'
    << (g.clip_to_image ? " clip-path=\"url(#render-area)\"" : "") << ">\n";
  int gradients = 0;
  for (const FigItem& item : g.items) write_item(o, item, gradients, g.id);
  for (const FigGroup& child : g.children) write_group(o, child);
  o << "</g>\n";
}

}  // namespace

void write_figure_svg(const std::string& path, const FigureDoc& doc, const FigureCanvas& render,
                      const std::string& software) {
  write_file_atomically(path, [&](std::ostream& o) {
    o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<!-- " << xml_escaped(software) << " -->\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" "
      << "version=\"1.1\" width=\"" << num(doc.width) << "pt\" height=\"" << num(doc.height)
      << "pt\" viewBox=\"0 0 " << num(doc.width) << ' ' << num(doc.height) << "\" font-family=\""
      << kFigureFont << "\" stroke-linecap=\"round\" stroke-linejoin=\"round\">\n";
    if (!doc.title.empty()) o << "<title>" << xml_escaped(doc.title) << "</title>\n";
    o << "<rect id=\"paper\" width=\"" << num(doc.width) << "\" height=\"" << num(doc.height)
      << "\" fill=\"" << hex(doc.paper) << "\"/>\n";
    const double scale = 72.0 / doc.dpi;
    o << "<image id=\"render\" x=\"" << num(doc.image_at.x) << "\" y=\"" << num(doc.image_at.y)
      << "\" width=\"" << num(doc.image_width * scale) << "\" height=\""
      << num(doc.image_height * scale)
      << "\" preserveAspectRatio=\"none\" xlink:href=\"data:image/png;base64,";
    Base64Writer base64(o);
    const cairo_status_t status =
        cairo_surface_write_to_png_stream(render.surface(), png_chunk, &base64);
    if (status != CAIRO_STATUS_SUCCESS)
      throw InputError(path, "",
                       std::string("cannot encode the render: ") + cairo_status_to_string(status),
                       "check the free memory");
    base64.finish();
    o << "\"/>\n";
    o << "<clipPath id=\"render-area\"><rect x=\"" << num(doc.image_at.x) << "\" y=\""
      << num(doc.image_at.y) << "\" width=\"" << num(doc.image_width * scale) << "\" height=\""
      << num(doc.image_height * scale) << "\"/></clipPath>\n";
    for (const FigGroup& g : doc.groups) write_group(o, g);
    o << "</svg>\n";
  });
}

}  // namespace tl
