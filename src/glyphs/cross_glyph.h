// cross_glyph.h — principal stress crosses, what structural engineers draw (issue 38): at each
// glyph's place two perpendicular bars along the eigenvectors, each of half-length
// scale · |λ| / λ_ref (the glyph's radii with "radii": "eigenvalues"), with arrow heads at both
// ends pointing outward for tension (λ > 0) and inward for compression (λ < 0), each bar in the
// colour of its sign. Flat line art on the plane (shading/line_art.h): the render draws it over
// the layers, a figure writes it as vector paths (group "glyph-crosses").
//
//   parameter          JSON key (scene "glyphs", shape "cross")  default      meaning
//   line_width_px      "line_width_px"       2                 the bars' width, pixels
//   tension_color      "tension_color"       [0.75,0.08,0.05]  bars with λ > 0
//   compression_color  "compression_color"   [0.05,0.2,0.7]    bars with λ < 0
//
// A head is 0.35 of its bar's half-length long (at most 4 line widths) and as wide as half its
// length on each side; bars shorter than half a pixel are left out.
//
// Worked example: the tensor diag(2, −1) with λ_ref = 2 and scale 1 at the origin: a tension bar
// along x from −1 to 1 with heads at ±1 pointing away from the centre, a compression bar along y
// from −0.5 to 0.5 with heads at ±0.5 pointing towards it.
#pragma once

#include <vector>

#include "glyphs/ellipsoid.h"
#include "shading/color.h"
#include "shading/line_art.h"

namespace tl {

struct CrossGlyphStyle {
  double line_width_px = 2;
  Rgb tension_color{0.75, 0.08, 0.05}, compression_color{0.05, 0.2, 0.7};
};

// ArtRun::group / ArtTriangle::group of a cross's marks: 0 tension, 1 compression.
inline constexpr int kCrossTension = 0, kCrossCompression = 1;

// The crosses of `glyphs` (their centres, axes and in-plane radii; the sign from their
// tensors); `world_per_pixel` sizes the heads' bound and the smallest bar.
LineArt cross_glyph_art(const std::vector<Ellipsoid>& glyphs, const CrossGlyphStyle& style,
                        double world_per_pixel);

}  // namespace tl
