#include "output/difference_png.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "core/error.h"
#include "output/rgb_image.h"

namespace tl {
namespace {

// The colour of one pixel of the map (8-bit sRGB-ish ramps: a picture to look at, not data).
std::array<unsigned char, 3> heat(float colour, bool data) {
  const auto byte = [](double v) {
    return static_cast<unsigned char>(std::lround(255 * std::clamp(v, 0.0, 1.0)));
  };
  if (colour > 1) {  // beyond the tolerance: red at 1×, yellow at 16× (log scale)
    const double t = std::log2(static_cast<double>(colour)) / 4;
    return {255, byte(t), 0};
  }
  if (data) return {255, 0, 255};
  if (colour > 0) return {0, byte(0.25 + 0.5 * colour), byte(0.35 + 0.65 * colour)};
  return {0, 0, 0};
}

}  // namespace

void write_difference_png(const DifferenceMap& map, const std::string& path) {
  if (map.width <= 0 || map.height <= 0)
    throw InputError(path, "", "nothing to draw: the comparison made no map", "");
  std::vector<unsigned char> bytes(map.colour.size() * 3);
  for (std::size_t i = 0; i < map.colour.size(); ++i) {
    const auto c = heat(map.colour[i], map.data[i] != 0);
    std::copy(c.begin(), c.end(), bytes.begin() + static_cast<std::ptrdiff_t>(3 * i));
  }
  write_rgb_image(path, map.width, map.height, bytes);
}

}  // namespace tl
