// figure_doc.h — a figure as plain data: the page, where the render sits on it, and the vector
// groups drawn above it (topology overlay, colour bars, legends, scale bar). The writers
// (cairo_figure.h: PDF and raster pages; svg_figure.h: SVG) draw exactly this, so every format
// shows the same figure, and tests can check the layout without parsing a file.
//
// Units are PostScript points (1/72 in), y down from the page's top-left corner. A group has an
// id (the SVG group's id, the PDF's structure) and items drawn in order.
#pragma once

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "shading/color.h"

namespace tl {

struct FigPoint {
  double x = 0, y = 0;
};

struct FigStroke {
  Rgb color;
  double width = 0;  // points; 0: not stroked
  double dash = 0;   // dash and gap length, points, from the path's start; 0: solid
};

struct FigPath {
  std::vector<FigPoint> points;
  bool closed = false;
  FigStroke stroke;
  std::optional<Rgb> fill;
};

struct FigCircle {
  FigPoint centre;
  double radius = 1;
  FigStroke stroke;
  std::optional<Rgb> fill;
};

enum class TextAlign { kLeft, kCentre, kRight };

struct FigText {
  FigPoint at;       // the baseline's left, centre or right end
  std::string text;  // UTF-8
  double size = 8;   // points
  TextAlign align = TextAlign::kLeft;
  Rgb color;
};

// A rectangle filled with a colour map's gradient (a colour bar), from `from` to `to` along x
// (horizontal) or from the bottom up (vertical). Stops are (position in [0, 1], linear RGB).
struct FigGradient {
  FigPoint top_left;
  double width = 0, height = 0;
  bool vertical = true;
  std::vector<std::pair<double, Rgb>> stops;
};

using FigItem = std::variant<FigPath, FigCircle, FigText, FigGradient>;

struct FigGroup {
  std::string id;              // letters, digits and '-' (an SVG id)
  bool clip_to_image = false;  // drawn only over the render (the overlay of a crop)
  std::vector<FigItem> items;
  std::vector<FigGroup> children;  // drawn after the items
};

struct FigureDoc {
  double width = 0, height = 0;           // the page, points
  double dpi = 300;                       // of the render: its pixels are 72 / dpi points
  FigPoint image_at;                      // the render's top-left corner on the page
  int image_width = 0, image_height = 0;  // its pixels
  Rgb paper{1, 1, 1};            // the page under everything (the render is flattened on it)
  std::vector<FigGroup> groups;  // above the render, bottom to top
  std::string title;             // the document's title (PDF info, SVG <title>)
};

// The font every writer uses (fonts-dejavu-core; measured with Cairo, so layouts agree).
inline constexpr const char* kFigureFont = "DejaVu Sans";

}  // namespace tl
