#include "shading/color.h"

#include <cmath>

namespace tl {

double linear_to_srgb(double c) {
  c = clamp01(c);
  return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
}

}  // namespace tl
