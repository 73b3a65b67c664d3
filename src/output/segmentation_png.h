// segmentation_png.h — a quick picture of a segmentation (cells by class, separatrices,
// refinement lines, degenerate points), for the docs and for eyeballing a result before the
// renderer is involved.
#pragma once

#include <string>

#include "segmentation/segmentation.h"

namespace tl {

// Longer image side `size` pixels; written atomically through OpenImageIO (PNG, TIFF, ...).
void write_segmentation_png(const Segmentation& s, const std::string& path, int size = 1024);

}  // namespace tl
