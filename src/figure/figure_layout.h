// figure_layout.h — places the render and its annotations on a page (figure_doc.h).
//
// What goes on the page is given as plain data (FigureContent: the colour scales, the overlay's
// legend entries, the scale bar's world size of a pixel, the overlay itself in the render's
// pixels); the pipeline fills it from a prepared scene (pipeline/figure_outputs.h). The layout
// stacks one block per annotation — colour bar, topology legend, glyph key, scale bar — in a
// column at
// the right of the render (margin-right), in a row beneath it (margin-bottom), or in a column
// on a white box inside one of its corners. Sizes follow the font: a vertical colour bar is one
// em wide and 40 % of the render's height long (6 to 24 em), tick labels on its right.
//
// Worked example: a 1024 × 512 render at 300 dpi is 245.76 × 122.88 pt; with one colour bar
// in the right margin at 8 pt the bar is 49.2 pt long, and the page grows by the column's width
// plus two 8-pt gaps, rounded up to whole pixels so the raster page holds the render pixel for
// pixel.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "figure/annotations.h"
#include "figure/figure_doc.h"
#include "render/film.h"
#include "shading/color_map.h"

namespace tl {

struct ColorBarSpec {
  std::string title;  // e.g. "relative shear τR", "major eigenvalue λ₁ (MPa)"
  double lo = 0, hi = 1;
  ColorMap map = ColorMap::kViridis;
};

enum class LegendSymbol { kLine, kDisc, kRing, kDot };

struct LegendEntry {
  LegendSymbol symbol = LegendSymbol::kLine;
  Rgb color;
  std::string label;
  bool dashed = false;  // a line symbol drawn dashed (compression trajectories)
};

// A glyph key: sample glyphs drawn at the figure's own scale (points), each with its label.
struct GlyphSample {
  double major_pt = 1, minor_pt = 1;  // the in-plane radii on the page
  std::string label;
};
struct GlyphLegendSpec {
  std::vector<GlyphSample> samples;
  std::string note;  // a last line, e.g. "λref = 0.246 MPa"
};

struct ScaleBarSpec {
  double world_per_pixel = 1;  // of the render
  std::string unit;            // the field's length unit ("" : none)
};

struct FigureContent {
  int image_width = 0, image_height = 0;  // the render's pixels (the crop window)
  double dpi = 300;
  std::string title;
  std::vector<ColorBarSpec> color_bars;
  std::vector<LegendEntry> topology_legend;  // empty: none
  std::string legend_title = "topology";     // its heading ("trajectories", "lines")
  std::optional<GlyphLegendSpec> glyph_legend;
  std::optional<ScaleBarSpec> scale_bar;
  // The overlay, with points in the render's pixels (x right, y down from its top-left) and
  // widths and radii in points; the layout moves the points onto the page.
  std::vector<FigGroup> overlay;
};

// `annotations` absent: the page is the render and its overlay, nothing else.
FigureDoc layout_figure(const FigureContent& content,
                        const std::optional<AnnotationsDesc>& annotations);

// The scale bar's length: the longest 1, 2 or 5 × 10^k world units not above `most` (the
// layout's bound: a quarter of the render's width, and in a column the column's width).
double scale_bar_length(double most);

}  // namespace tl
