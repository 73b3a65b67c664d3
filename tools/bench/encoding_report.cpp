// encoding_report — what a reader can decode from a figure, measured on the render itself
// (issue 13's measures). A plain program that prints figures, not a test.
//
//   build/tools/bench/encoding_report scene.json [size=1024] [spp=4] [key.path=value ...]
//
// Renders the scene in memory at `size` wide and prints:
//   - the field's scale (λ_ref, A);
//   - Eq. 5's density contrast: the stripe image is cut at the middle luminance of the domain
//     pixels (halfway between the darkest and the brightest), and an edge is a pair of
//     horizontally or vertically neighbouring domain pixels on different sides of the cut. The
//     edge density (edges per pixel) of the most compressed fifth of the domain pixels (lowest
//     λ2, from the data channel) is divided by that of the most expanded fifth (highest λ2).
//     Stripes of even width on screen give about 1 whatever the stress; Eq. 5 makes compressed
//     regions denser (> 1);
//   - for scenes with glyphs: how many, how many were shrunk to fit their cell, the in-plane
//     axis-ratio range.
//
// Measured on this machine, 1024², 4 spp: see docs/visual-vocabulary.md (the table there names
// the command of each figure).
#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "common/bench_args.h"
#include "common/scene_render.h"
#include "glyphs/glyph_placement.h"

int main(int argc, char** argv) {
  using namespace tl;
  const char* usage = "encoding_report scene.json [size=1024] [spp=4] [key.path=value ...]";
  const BenchArgs args(argc, argv, usage,
                       "Eq. 5 edge-density contrast, field scale and glyph fit of a figure");
  const SceneRenderArgs a = scene_render_args(args, argc, argv, usage);
  const int spp = a.spp;
  try {
    const SceneRender r = render_scene_file(a.path, a.size, a.spp, a.overrides);
    const SceneDesc& scene = r.scene;
    const std::unique_ptr<PreparedScene>& prepared = r.prepared;
    const FilmBand& film = r.film;
    const int w = r.width, h = r.height;
    fmt::print("{}: {}x{}, {} spp\n", argv[1], w, h, spp);
    fmt::print("  scale: lambda_ref {:.4g}, A {:.4g}\n", prepared->field_scale.lambda_ref,
               prepared->field_scale.relative_shear_constant);

    const auto domain = [&](int x, int y) {
      const FilmPixel& p = film.at(x, y);
      return p.cell_id != kNoCell && p.glyph_id == kNoCell;
    };
    const auto luminance = [&](int x, int y) {
      const FilmPixel& p = film.at(x, y);
      return 0.2126 * p.r + 0.7152 * p.g + 0.0722 * p.b;
    };
    double lo = INFINITY, hi = -INFINITY;
    std::vector<float> lambda2;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        if (domain(x, y)) {
          lo = std::min(lo, luminance(x, y)), hi = std::max(hi, luminance(x, y));
          lambda2.push_back(film.at(x, y).lambda2);
        }
    if (lambda2.size() < 100) throw std::runtime_error("fewer than 100 domain pixels");
    std::vector<float> sorted = lambda2;
    std::sort(sorted.begin(), sorted.end());
    const float low_fifth = sorted[sorted.size() / 5], high_fifth = sorted[sorted.size() * 4 / 5];
    const double cut = 0.5 * (lo + hi);
    double edges[2] = {0, 0}, pixels[2] = {0, 0};  // [0] compressed, [1] expanded
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        if (!domain(x, y)) continue;
        const float l2 = film.at(x, y).lambda2;
        const int group = l2 <= low_fifth ? 0 : l2 >= high_fifth ? 1 : -1;
        if (group < 0) continue;
        ++pixels[group];
        const bool dark = luminance(x, y) < cut;
        if (x + 1 < w && domain(x + 1, y) && (luminance(x + 1, y) < cut) != dark) ++edges[group];
        if (y + 1 < h && domain(x, y + 1) && (luminance(x, y + 1) < cut) != dark) ++edges[group];
      }
    const double dc = edges[0] / std::max(1.0, pixels[0]), de = edges[1] / std::max(1.0, pixels[1]);
    fmt::print(
        "  edge density (edges per pixel): compressed fifth (lambda2 <= {:.3g}) {:.4f}, "
        "expanded fifth (lambda2 >= {:.3g}) {:.4f}\n",
        low_fifth, dc, high_fifth, de);
    fmt::print("  compressed / expanded: {:.3f}\n", de > 0 ? dc / de : 0.0);

    if (scene.glyphs) {
      GlyphPlacementParams placement = scene.glyphs->placement;
      placement.mapping.lambda_ref = prepared->field_scale.lambda_ref;
      GlyphPlacementStats st;
      place_glyphs(prepared->stages.field, *prepared->locator, prepared->stages.cells, placement,
                   &st);
      fmt::print(
          "  glyphs: {}, shrunk to fit their cell {}, axis ratio {:.2f} to {:.2f}, "
          "scale {:.4g}\n",
          prepared->glyphs.size(), st.shrunk, st.min_axis_ratio, st.max_axis_ratio, st.scale);
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "encoding_report: %s\n", e.what());
    return 1;
  }
  return 0;
}
