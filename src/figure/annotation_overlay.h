// annotation_overlay.h — the annotations of a figure page burnt into the render's colour, for
// an EXR that should carry them (scene key "output.annotations_in_exr"). The annotations group
// of the page is rasterized once by Cairo (transparent, 8-bit sRGB, premultiplied) over the
// render window at its own pixels, then composited band by band over the film's linear
// premultiplied colour ("over"); the data channels are never touched. Only pages whose
// annotations lie inside the render (inside-* placements) can be burnt in.
#pragma once

#include <string>

#include "figure/figure_doc.h"
#include "render/film.h"

typedef struct _cairo_surface cairo_surface_t;

namespace tl {

class AnnotationOverlay {
 public:
  // `group`: the id of the page group to burn in ("annotations"); `window`: the render's.
  AnnotationOverlay(const FigureDoc& doc, const std::string& group, const PixelRect& window);
  ~AnnotationOverlay();
  AnnotationOverlay(const AnnotationOverlay&) = delete;
  AnnotationOverlay& operator=(const AnnotationOverlay&) = delete;

  void apply(FilmBand& band) const;

 private:
  PixelRect window_;
  cairo_surface_t* surface_ = nullptr;
};

}  // namespace tl
