// print_size.h — a film's size on paper: of its width in pixels, its dpi and its width in
// millimetres, two give the third.
//
//   "film": {"print": "double-column"}            178 mm wide at 300 dpi: 2102 pixels
//   "film": {"size_mm": [178, 0], "width": 1024}  178 mm wide, 1024 pixels: 146.1 dpi
//   "film": {"width": 1024}                       1024 pixels at 300 dpi: 86.7 mm wide
//
// Presets, the sizes journals and poster printers ask for (halftones at ≥ 300 dpi):
//   single-column  85 mm wide     double-column  178 mm wide   (height: the camera's aspect)
//   a0-portrait    841 × 1189 mm  a0-landscape   1189 × 841 mm
// A height in millimetres fixes the pixel height too (the camera frames the domain inside it).
// Giving all three of width, dpi and size_mm is an error: one of them would be ignored. With a
// preset, --size WxH keeps the paper size and lowers the dpi: a quick preview of a print scene.
#pragma once

#include <array>
#include <optional>
#include <string>

namespace tl {

struct PrintRequest {
  std::optional<int> width, height;  // pixels, when the scene gives them
  std::optional<double> dpi;
  std::array<double, 2> size_mm{0, 0};  // 0: not given (height 0: from the aspect)
  std::string preset;                   // "" or one of print_presets()
};

struct PrintResolution {
  int width = 1024, height = 0;  // height 0: from the camera's aspect
  double dpi = 300;
};

// Throws InputError (naming `file` and `where`, e.g. "film") for a conflict or a size out of
// range (more than 2^20 pixels across).
PrintResolution resolve_print_size(const PrintRequest& request, const std::string& file,
                                   const std::string& where);

// The paper size of `pixels` at `dpi`, in millimetres.
inline double pixels_to_mm(double pixels, double dpi) {
  return pixels / dpi * 25.4;
}

const std::array<const char*, 4>& print_presets();

}  // namespace tl
