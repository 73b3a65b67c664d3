// glyph_style.h — how glyphs are shaded (§5.1, Fig. 5).
//
//   parameter        JSON key (scene "glyphs")  default                meaning
//   color            "color"       {scalar: tauR, map: light-dark-blue, range: auto}
//                                  a scalar colour (scalar_color_layer.h): the paper's light
//                                  blue for isotropic, dark blue for anisotropic tensors
//   ambient          "ambient"     0.3         light that reaches every point
//   diffuse          "diffuse"     0.7         Lambert term of the key light
//   light            "light"       [-1, 1, 2]  direction towards the key light (world); the
//                                              camera's headlight adds to it (half weight)
//   shadows          "shadows"     false       glyphs cast ray-traced shadows on the plane
//   shadow_strength  "shadow_strength" 0.5     how much light a shadow takes away, [0, 1]
//   outline          "outline"     0           darken where the surface turns away from the
//                                              viewer: |n·v| below this is drawn dark
#pragma once

#include "field/vec.h"
#include "glyphs/cross_glyph.h"
#include "glyphs/ellipsoid.h"
#include "shading/color.h"
#include "shading/scalar_color_layer.h"

namespace tl {

struct GlyphStyle {
  ScalarColorLayer color{Scalar::kTauR, ColorMap::kLightDarkBlue, true, 0, 1};
  double ambient = 0.3, diffuse = 0.7;
  Vec3 light{-1, 1, 2};
  bool shadows = false;
  double shadow_strength = 0.5;
  double outline = 0;
  CrossGlyphStyle cross;  // shape "cross" (cross_glyph.h's keys)
};

// What does not change over a glyph's surface, computed once per glyph: its tensor's eigen
// analysis and invariants, and its base colour.
struct GlyphLook {
  Eigen2 eigen;
  Invariants invariants;
  Rgb base;
};
GlyphLook glyph_look(const GlyphStyle& style, const Ellipsoid& glyph,
                     double relative_shear_constant);

// `view` is the direction from the surface towards the camera.
Rgba shade_glyph(const GlyphStyle& style, const GlyphLook& look, Vec3 normal, Vec3 view);

}  // namespace tl
