// svg_figure.h — a FigureDoc as SVG, written by hand rather than through Cairo's SVG surface:
// Cairo turns text into glyph outlines and groups into anonymous clips, while a figure's user
// wants to restyle it in Inkscape or Illustrator — so every group is a <g> with its FigGroup's
// id, labels stay <text> (font-family kFigureFont), and colour bars are <linearGradient>s. The
// render is one <image> (a PNG at its full pixel size, base64-encoded in the file, streamed so
// a poster's image is never held twice). Written to a temporary name first.
#pragma once

#include <string>

#include "figure/figure_canvas.h"
#include "figure/figure_doc.h"

namespace tl {

void write_figure_svg(const std::string& path, const FigureDoc& doc, const FigureCanvas& render,
                      const std::string& software);

}  // namespace tl
