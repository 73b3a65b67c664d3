// text_metrics.h — how wide a label is in the figure font (kFigureFont), measured with Cairo's
// own font machinery, so the layout leaves the room the PDF, SVG and raster pages then use.
// Not thread-safe (one layout at a time).
#pragma once

#include <string>

namespace tl {

double text_width_pt(const std::string& utf8, double size_pt);
// The font's ascent (above the baseline) at `size_pt`.
double text_ascent_pt(double size_pt);

}  // namespace tl
