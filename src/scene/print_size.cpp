#include "scene/print_size.h"

#include <fmt/core.h>

#include <cmath>

#include "core/error.h"

namespace tl {
namespace {

constexpr double kMmPerInch = 25.4;
constexpr int kMaxPixels = 1 << 20;
constexpr double kMinDpi = 1, kMaxDpi = 1e5;  // film.dpi's range (scene_file.cpp)

std::array<double, 2> preset_size_mm(const std::string& name) {
  if (name == "single-column") return {85, 0};
  if (name == "double-column") return {178, 0};
  if (name == "a0-portrait") return {841, 1189};
  return {1189, 841};  // a0-landscape
}

}  // namespace

const std::array<const char*, 4>& print_presets() {
  static const std::array<const char*, 4> names{"single-column", "double-column", "a0-portrait",
                                                "a0-landscape"};
  return names;
}

PrintResolution resolve_print_size(const PrintRequest& request, const std::string& file,
                                   const std::string& where) {
  PrintResolution out;
  std::array<double, 2> mm = request.size_mm;
  if (!request.preset.empty()) {
    if (mm[0] > 0)
      throw InputError(file, where + ".print", "both a print preset and size_mm are given",
                       "keep one of them");
    mm = preset_size_mm(request.preset);
  }
  if (mm[0] <= 0) {  // no paper size asked: the pixels at the dpi
    if (mm[1] > 0)
      throw InputError(file, where + ".size_mm", "a height without a width",
                       "give the width in millimetres, e.g. [178, 0]");
    out.width = request.width.value_or(out.width);
    out.height = request.height.value_or(0);
    out.dpi = request.dpi.value_or(out.dpi);
    return out;
  }
  if (request.width && request.dpi)
    throw InputError(file, where,
                     "film.width, film.dpi and a paper size are all given: one would be ignored",
                     "give two of them: the third follows");
  if (request.width) {  // the pixels fill the paper: the dpi follows
    out.width = *request.width;
    out.dpi = out.width * kMmPerInch / mm[0];
    // The same range film.dpi has (a PNG stores the density as whole pixels per metre in 32
    // bits; 1.6e8 dpi wrapped there).
    if (out.dpi < kMinDpi || out.dpi > kMaxDpi)
      throw InputError(file, where,
                       fmt::format("{} pixels across {} mm is {:.4g} dpi, outside [{}, {:g}]",
                                   out.width, mm[0], out.dpi, kMinDpi, kMaxDpi),
                       "give a width or a paper size that makes a dpi in range");
  } else {
    out.dpi = request.dpi.value_or(out.dpi);
    const double px = std::round(mm[0] / kMmPerInch * out.dpi);
    if (px > kMaxPixels)
      throw InputError(file, where,
                       fmt::format("{} mm at {} dpi is {:.0f} pixels across, more than 2^20", mm[0],
                                   out.dpi, px),
                       "lower film.dpi");
    out.width = std::max(1, static_cast<int>(px));
  }
  out.height = request.height.value_or(0);
  if (mm[1] > 0) {
    const double px = std::max(1.0, std::round(mm[1] / kMmPerInch * out.dpi));
    if (px > kMaxPixels)
      throw InputError(
          file, where,
          fmt::format("{} mm high at {:.4g} dpi is more than 2^20 pixels", mm[1], out.dpi),
          "lower film.dpi");
    if (out.height > 0 && std::abs(out.height - px) > 1)
      throw InputError(file, where + ".height",
                       fmt::format("{} pixels high disagrees with {} × {} mm at {:.4g} dpi ({:.0f} "
                                   "pixels)",
                                   out.height, mm[0], mm[1], out.dpi, px),
                       "give height 0 (from the paper's aspect) or a size_mm of that aspect");
    if (out.height == 0) out.height = static_cast<int>(px);
  }
  return out;
}

}  // namespace tl
