#include "output/quantize8.h"

#include <cmath>

#include "shading/color.h"

namespace tl {

uint8_t round_to_8_bits(double v) {
  return static_cast<uint8_t>(std::round(clamp01(v) * 255.0));
}

const Quantizer8& srgb8_table() {
  static const Quantizer8 table([](double x) { return round_to_8_bits(linear_to_srgb(x)); });
  return table;
}

const Quantizer8& linear8_table() {
  static const Quantizer8 table([](double x) { return round_to_8_bits(x); });
  return table;
}

}  // namespace tl
