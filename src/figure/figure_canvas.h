// figure_canvas.h — the render's colour as a printed page shows it: composited over the paper
// colour and sRGB-encoded to 8 bits, in a Cairo RGB24 surface (4 bytes a pixel) that the PDF,
// SVG and raster page writers embed at full resolution. Filled band by band from the renderer.
#pragma once

#include <memory>

#include "render/film.h"
#include "shading/color.h"

typedef struct _cairo_surface cairo_surface_t;

namespace tl {

class FigureCanvas {
 public:
  FigureCanvas(const PixelRect& window, Rgb paper);  // paper: linear RGB
  ~FigureCanvas();
  FigureCanvas(const FigureCanvas&) = delete;
  FigureCanvas& operator=(const FigureCanvas&) = delete;

  void write_band(const FilmBand& band);
  cairo_surface_t* surface() const { return surface_; }
  const PixelRect& window() const { return window_; }

 private:
  PixelRect window_;
  Rgb paper_;
  cairo_surface_t* surface_ = nullptr;
};

}  // namespace tl
