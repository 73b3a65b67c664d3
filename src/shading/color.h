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

inline Rgba operator+(Rgba a, Rgba b) {
  return {a.r + b.r, a.g + b.g, a.b + b.b, a.a + b.a};
}
inline Rgba operator*(double k, Rgba c) {
  return {k * c.r, k * c.g, k * c.b, k * c.a};
}
inline Rgb operator*(double k, Rgb c) {
  return {k * c.r, k * c.g, k * c.b};
}

inline Rgba opaque(Rgb c, double alpha = 1.0) {
  return {c.r * alpha, c.g * alpha, c.b * alpha, alpha};
}

// `top` over `bottom` (Porter–Duff, premultiplied).
inline Rgba over(Rgba top, Rgba bottom) {
  const double k = 1.0 - top.a;
  return {top.r + k * bottom.r, top.g + k * bottom.g, top.b + k * bottom.b, top.a + k * bottom.a};
}

// `top` multiplied onto `bottom`: where top is opaque the colours multiply, where it is
// transparent bottom shows unchanged; the coverage stays bottom's.
inline Rgba multiply(Rgba top, Rgba bottom) {
  const double k = 1.0 - top.a;
  return {bottom.r * (k + top.r), bottom.g * (k + top.g), bottom.b * (k + top.b), bottom.a};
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
