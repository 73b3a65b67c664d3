// color_map.h — colour maps from a scalar in [0, 1] to linear RGB.
//
//   kViridis   perceptually uniform, dark blue → green → yellow (the default for scalars)
//   kBlueRed   the paper's relative-shear colouring: light blue (isotropic) → red (anisotropic)
//   kCoolWarm  Moreland's diverging map: blue → light grey → red (signed scalars: λ, det)
//   kLightDarkBlue  the paper's glyph colouring: light blue (isotropic) → dark blue
//   kGray      black → white
//   kCividis   viridis for colour-vision deficiency: dark blue → grey → yellow
// Values outside [0, 1] are clamped; NaN maps to the lowest colour.
#pragma once

#include <string>

#include "shading/color.h"

namespace tl {

enum class ColorMap { kViridis, kBlueRed, kCoolWarm, kLightDarkBlue, kGray, kCividis };

Rgb evaluate(ColorMap map, double x);

// "viridis", "blue-red", "cool-warm", "light-dark-blue", "gray", "cividis"; false for an
// unknown name. Diverging maps (cool-warm, blue-red) put 0 in the middle of an automatic range
// of a signed scalar (λ1, λ2, det, trace), so the middle colour means zero stress.
bool parse_color_map(const std::string& name, ColorMap& out);
bool is_diverging(ColorMap map);
inline const char* kColorMapNames[] = {"viridis",         "blue-red", "cool-warm",
                                       "light-dark-blue", "gray",     "cividis"};

}  // namespace tl
