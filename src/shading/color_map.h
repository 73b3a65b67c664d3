// color_map.h — colour maps from a scalar in [0, 1] to linear RGB.
//
//   kViridis   perceptually uniform, dark blue → green → yellow (the default for scalars)
//   kBlueRed   the paper's relative-shear colouring: light blue (isotropic) → red (anisotropic)
//   kGray      black → white
// Values outside [0, 1] are clamped; NaN maps to the lowest colour.
#pragma once

#include <string>

#include "shading/color.h"

namespace tl {

enum class ColorMap { kViridis, kBlueRed, kGray };

Rgb evaluate(ColorMap map, double x);

// "viridis", "blue-red", "gray"; false for an unknown name.
bool parse_color_map(const std::string& name, ColorMap& out);

}  // namespace tl
