// cairo_figure.h — a FigureDoc through Cairo: a PDF (vector paths and text, fonts embedded as
// subsets, the render embedded once at its pixel size) or a raster page (PNG 8-bit, TIFF
// 16-bit) at the render's dpi, the render copied pixel for pixel. Both go to a temporary name
// first, like every output.
//
// Each group is drawn as its own PDF transparency group (a form XObject), so editors such as
// Illustrator and Inkscape open it as one group.
#pragma once

#include <string>

#include "figure/figure_canvas.h"
#include "figure/figure_doc.h"

typedef struct _cairo cairo_t;

namespace tl {

void write_figure_pdf(const std::string& path, const FigureDoc& doc, const FigureCanvas& render,
                      const std::string& software);

// The page rasterized at doc.dpi; `path` ends in .png or .tif/.tiff (resolution tags: the dpi).
void write_figure_raster(const std::string& path, const FigureDoc& doc, const FigureCanvas& render,
                         const std::string& software);

// The page's groups (not its paper nor its render) on `cr`, in points.
void draw_page_groups(cairo_t* cr, const FigureDoc& doc);

// The page's size in pixels at its dpi (the layout makes it whole).
int page_pixels(double points, double dpi);

}  // namespace tl
