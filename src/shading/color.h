// color.h — linear RGB(A) colours and the few operations layers need.
//
// Colours are linear (not sRGB) and RGBA values are premultiplied by alpha, as EXR expects:
// `over` composites a layer on what lies below it.
#pragma once

#include <algorithm>

namespace tl {

struct Rgb {
  double r = 0, g = 0, b = 0;
};

struct Rgba {
  double r = 0, g = 0, b = 0, a = 0;  // premultiplied
};

inline Rgba opaque(Rgb c, double alpha = 1.0) {
  return {c.r * alpha, c.g * alpha, c.b * alpha, alpha};
}

// `top` over `bottom` (Porter–Duff, premultiplied).
inline Rgba over(Rgba top, Rgba bottom) {
  const double k = 1.0 - top.a;
  return {top.r + k * bottom.r, top.g + k * bottom.g, top.b + k * bottom.b, top.a + k * bottom.a};
}

inline Rgb mix(Rgb a, Rgb b, double f) {
  return {a.r + (b.r - a.r) * f, a.g + (b.g - a.g) * f, a.b + (b.b - a.b) * f};
}

inline double clamp01(double x) {
  return std::clamp(x, 0.0, 1.0);
}

// The sRGB transfer function (IEC 61966-2-1) for previews.
double linear_to_srgb(double linear);

}  // namespace tl
