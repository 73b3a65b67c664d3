#include "shading/color_map.h"

#include <array>
#include <cmath>

namespace tl {
namespace {

// Piecewise-linear maps through evenly spaced control colours (linear RGB). The viridis stops
// are the published sRGB values at 0, 1/8, …, 1 converted to linear.
constexpr std::array<Rgb, 9> kViridisStops{{{0.0622, 0.0000, 0.0763},
                                            {0.0814, 0.0253, 0.2384},
                                            {0.0545, 0.0971, 0.3032},
                                            {0.0324, 0.1824, 0.3064},
                                            {0.0230, 0.2807, 0.2937},
                                            {0.0319, 0.3923, 0.2480},
                                            {0.1600, 0.5073, 0.1430},
                                            {0.4793, 0.6111, 0.0386},
                                            {0.9560, 0.7817, 0.0152}}};
// Cividis (Nuñez, Anderton & Renslow 2018): viridis made readable with colour-vision deficiency,
// dark blue → grey → yellow; the sRGB stops #00204D, #414D6B, #7C7B78, #BCAF6F, #FFEA46 at
// 0, ¼, ½, ¾, 1 in linear RGB.
constexpr std::array<Rgb, 5> kCividisStops{{{0.0000, 0.0144, 0.0742},
                                            {0.0529, 0.0742, 0.1470},
                                            {0.2016, 0.1981, 0.1878},
                                            {0.5029, 0.4287, 0.1590},
                                            {1.0000, 0.8228, 0.0612}}};
constexpr std::array<Rgb, 3> kBlueRedStops{
    {{0.45, 0.70, 0.95}, {0.85, 0.85, 0.85}, {0.80, 0.05, 0.03}}};
// Moreland's cool-warm stops (sRGB (59,76,192), (221,221,221), (180,4,38)) in linear RGB.
constexpr std::array<Rgb, 3> kCoolWarmStops{
    {{0.0441, 0.0722, 0.5271}, {0.7230, 0.7230, 0.7230}, {0.4564, 0.0012, 0.0194}}};
constexpr std::array<Rgb, 2> kLightDarkBlueStops{{{0.55, 0.78, 0.95}, {0.01, 0.05, 0.32}}};
constexpr std::array<Rgb, 2> kGrayStops{{{0, 0, 0}, {1, 1, 1}}};

template <std::size_t N>
Rgb piecewise(const std::array<Rgb, N>& stops, double x) {
  if (!(x > 0)) return stops.front();
  if (x >= 1) return stops.back();
  const double f = x * (N - 1);
  const std::size_t i = static_cast<std::size_t>(f);
  return mix(stops[i], stops[i + 1], f - static_cast<double>(i));
}

}  // namespace

Rgb evaluate(ColorMap map, double x) {
  switch (map) {
    case ColorMap::kViridis:
      return piecewise(kViridisStops, x);
    case ColorMap::kBlueRed:
      return piecewise(kBlueRedStops, x);
    case ColorMap::kCoolWarm:
      return piecewise(kCoolWarmStops, x);
    case ColorMap::kLightDarkBlue:
      return piecewise(kLightDarkBlueStops, x);
    case ColorMap::kGray:
      return piecewise(kGrayStops, x);
    case ColorMap::kCividis:
      return piecewise(kCividisStops, x);
  }
  return {};
}

bool parse_color_map(const std::string& name, ColorMap& out) {
  static const ColorMap maps[] = {ColorMap::kViridis,       ColorMap::kBlueRed, ColorMap::kCoolWarm,
                                  ColorMap::kLightDarkBlue, ColorMap::kGray,    ColorMap::kCividis};
  for (std::size_t i = 0; i < std::size(maps); ++i)
    if (name == kColorMapNames[i]) {
      out = maps[i];
      return true;
    }
  return false;
}

bool is_diverging(ColorMap map) {
  return map == ColorMap::kCoolWarm || map == ColorMap::kBlueRed;
}

}  // namespace tl
