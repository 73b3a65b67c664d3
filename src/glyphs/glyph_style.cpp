#include "glyphs/glyph_style.h"

#include <algorithm>
#include <cmath>

namespace tl {

GlyphLook glyph_look(const GlyphStyle& style, const Ellipsoid& glyph, double A) {
  GlyphLook look;
  look.eigen = eigen_decompose(glyph.tensor);
  look.invariants = compute_invariants(look.eigen, A);
  const ScalarColorLayer& c = style.color;
  const double v = scalar_value(c.scalar, look.eigen, look.invariants);
  look.base = evaluate(c.map, c.hi > c.lo ? (v - c.lo) / (c.hi - c.lo) : 0.5);
  return look;
}

Rgba shade_glyph(const GlyphStyle& style, const GlyphLook& look, Vec3 normal, Vec3 view) {
  const Vec3 n = dot(normal, view) < 0 ? -1.0 * normal : normal;  // seen from the camera's side
  const double key = std::max(0.0, dot(n, normalized(style.light)));
  const double head = std::max(0.0, dot(n, view));
  double light = style.ambient + style.diffuse * (0.5 * head + key) / 1.5;
  if (style.outline > 0 && std::abs(dot(n, view)) < style.outline) light *= 0.15;
  return opaque(light * look.base);
}

}  // namespace tl
