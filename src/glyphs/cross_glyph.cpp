#include "glyphs/cross_glyph.h"

#include <algorithm>

#include "field/eigen2.h"

namespace tl {
namespace {

// One bar of a cross: from centre − r·u to centre + r·u, heads at both ends.
void add_bar(Vec2 centre, Vec2 u, double r, bool tension, const CrossGlyphStyle& style,
             double world_per_pixel, uint32_t glyph, LineArt& art) {
  const int group = tension ? kCrossTension : kCrossCompression;
  const Rgb color = tension ? style.tension_color : style.compression_color;
  const double bound = world_per_pixel > 0 ? 4 * style.line_width_px * world_per_pixel : r;
  const double head = std::min(0.35 * r, bound);
  const Vec2 n{-u.y, u.x};
  // A tension bar stops inside its heads' tips (its round cap would show past them).
  const double reach = tension ? r - 0.5 * head : r;
  art.runs.push_back(
      {{centre - reach * u, centre + reach * u}, color, style.line_width_px, false, group, glyph});
  for (double side : {1.0, -1.0}) {
    const Vec2 end = centre + (side * r) * u, back = end - (side * head) * u;
    const Vec2 tip = tension ? end : back, base = tension ? back : end;
    art.triangles.push_back(
        {tip, base + (0.5 * head) * n, base - (0.5 * head) * n, color, group, glyph});
  }
}

}  // namespace

LineArt cross_glyph_art(const std::vector<Ellipsoid>& glyphs, const CrossGlyphStyle& style,
                        double world_per_pixel) {
  LineArt art;
  for (uint32_t i = 0; i < glyphs.size(); ++i) {
    const Ellipsoid& g = glyphs[i];
    const Eigen2 e = eigen_decompose(g.tensor);
    const Vec2 centre{g.centre.x, g.centre.y};
    for (int k = 0; k < 2; ++k) {
      const double r = g.radius[k];
      if (!(r > 0.5 * world_per_pixel)) continue;
      add_bar(centre, {g.axis[k].x, g.axis[k].y}, r, (k == 0 ? e.lambda1 : e.lambda2) > 0, style,
              world_per_pixel, i, art);
    }
  }
  return art;
}

}  // namespace tl
