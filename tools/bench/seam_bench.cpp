// seam_bench — how much the cell sides show in a render: the orientation-matched ratio of the
// luminance step between neighbouring pixels in different cells to the step between neighbours
// inside one cell (issue 12's measure; 1 for a texture that does not see the cells).
//
//   build/tools/bench/seam_bench scene.json [size=1024] [spp=4] [key.path=value ...]
//
// Renders the scene in memory (its own framing, `size` wide), then takes every pair of
// horizontally or vertically neighbouring pixels whose centres both hit the domain (no glyph).
// A pair's step is |L(a) − L(b)|, L the luminance of the linear colour. Stripes make the step
// depend on how the pair lies to them, so pairs are binned by the angle between the pair and
// the normal of the major stripes (the minor eigenvector of the field at the first pixel's
// centre), in 10° bins; within a bin the mean step of pairs across a cell side is compared with
// that of pairs inside a cell, and the ratio is the boundary pairs' total step over what the
// interior means of their bins predict. Prints the ratio, the pair counts, and per bin the two
// means. A plain program, not a test: figures are for reading, not asserting.
//
// Measured on this machine, fig4a at 1024², 4 spp: 1.963 with layers.0.coordinates=cell (the
// paper's per-cell (s, t)), 0.994 with the global phase; scenes/fem-two-punches.json (FreeFEM):
// 1.761 and 0.805.
#include <fmt/core.h>

#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "common/bench_args.h"
#include "common/scene_render.h"
#include "field/eigen2.h"

int main(int argc, char** argv) {
  using namespace tl;
  const BenchArgs args(argc, argv, "seam_bench scene.json [size=1024] [spp=4] [key.path=value ...]",
                       "orientation-matched luminance step across cell sides / inside cells");
  const SceneRenderArgs a = scene_render_args(
      args, argc, argv, "seam_bench scene.json [size=1024] [spp=4] [key.path=value ...]");
  const int spp = a.spp;
  try {
    const SceneRender rendered = render_scene_file(a.path, a.size, a.spp, a.overrides);
    const std::unique_ptr<PreparedScene>& prepared = rendered.prepared;
    const FilmBand& film = rendered.film;
    const int w = rendered.width, h = rendered.height;
    // The major stripes' normal at each pixel centre (the minor eigenvector), where it hits.
    std::vector<Vec2> normal(static_cast<std::size_t>(w) * h);
    std::vector<bool> usable(normal.size(), false);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        const FilmPixel& p = film.at(x, y);
        if (p.cell_id == kNoCell || p.glyph_id != kNoCell) continue;
        const Ray r = prepared->camera.generate(x + 0.5, y + 0.5).ray;
        if (r.direction.z == 0) continue;
        const double t = -r.origin.z / r.direction.z;
        const Vec2 q{r.origin.x + t * r.direction.x, r.origin.y + t * r.direction.y};
        const auto at = prepared->locator->locate(q);
        if (!at) continue;
        const Eigen2 e = eigen_decompose(interpolate_at(prepared->stages.field, *at));
        normal[static_cast<std::size_t>(y) * w + x] = e.minor;
        usable[static_cast<std::size_t>(y) * w + x] = true;
      }
    const auto luminance = [&](int x, int y) {
      const FilmPixel& p = film.at(x, y);
      return 0.2126 * p.r + 0.7152 * p.g + 0.0722 * p.b;
    };
    constexpr int kBins = 9;
    std::array<double, kBins> sum_in{}, sum_out{};
    std::array<double, kBins> n_in{}, n_out{};  // pair counts
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        if (!usable[static_cast<std::size_t>(y) * w + x]) continue;
        for (const auto [dx, dy] : {std::array<int, 2>{1, 0}, std::array<int, 2>{0, 1}}) {
          const int x2 = x + dx, y2 = y + dy;
          if (x2 >= w || y2 >= h || !usable[static_cast<std::size_t>(y2) * w + x2]) continue;
          // The pair's direction in the domain: image x is world x, image y is world −y for the
          // default camera; the angle only needs |cos|.
          const Vec2 n = normal[static_cast<std::size_t>(y) * w + x];
          const double c = std::abs(dx ? n.x : n.y) / std::max(1e-300, length(n));
          const double angle = std::acos(std::min(1.0, c)) * 180 / std::numbers::pi;
          const int bin = std::min(kBins - 1, static_cast<int>(angle / 10));
          const double step = std::abs(luminance(x, y) - luminance(x2, y2));
          if (film.at(x, y).cell_id != film.at(x2, y2).cell_id)
            sum_out[bin] += step, ++n_out[bin];
          else
            sum_in[bin] += step, ++n_in[bin];
        }
      }
    double boundary = 0, expected = 0;
    double pairs_out = 0, pairs_in = 0;
    for (int b = 0; b < kBins; ++b) {
      pairs_out += n_out[b], pairs_in += n_in[b];
      if (n_in[b] == 0 || n_out[b] == 0) continue;
      boundary += sum_out[b];
      expected += n_out[b] * (sum_in[b] / n_in[b]);
    }
    fmt::print("{}: {}x{}, {} spp\n", argv[1], w, h, spp);
    fmt::print("  step ratio across cell sides / inside cells (orientation-matched): {:.3f}\n",
               expected > 0 ? boundary / expected : 0.0);
    fmt::print("  pairs: {} across cell sides, {} inside cells\n", pairs_out, pairs_in);
    for (int b = 0; b < kBins; ++b)
      if (n_out[b] > 0 && n_in[b] > 0)
        fmt::print("  {:2d}-{:2d} deg: across {:.4f} ({} pairs), inside {:.4f}\n", 10 * b,
                   10 * b + 10, sum_out[b] / n_out[b], n_out[b], sum_in[b] / n_in[b]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "seam_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
