// glyph_bench — analytic ellipsoid glyphs: 4 096 glyphs on a 64 × 64 grid over a plain
// background, 2048², 4 spp, shaded (diffuse + headlight + ambient), no shadows; 1 and 2 threads.
//
//   build/tools/bench/glyph_bench [size=2048] [grid=64] [spp=4]
//
// Prints wall time (best of three) and the process's peak RSS. For comparison: teem's
// `tend glyph -rt` at the same glyph count, resolution and samples takes about 4 s on this
// machine kind (the figure).
#include <sys/resource.h>
#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include <fmt/core.h>
#include <chrono>
#include <cmath>
#include <string>

#include "render/renderer.h"

int main(int argc, char** argv) {
  using namespace tl;
  const int size = argc > 1 ? std::stoi(argv[1]) : 2048;
  const int grid = argc > 2 ? std::stoi(argv[2]) : 64;
  const int spp = argc > 3 ? std::stoi(argv[3]) : 4;
  // The plain background: one square cell [0, 1]² with an isotropic tensor.
  TensorField2 field;
  field.mesh.points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  field.mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
  field.tensors.assign(4, SymTensor2{1, 0, 1});
  CellGeometry cells;
  CellMesh m;
  m.parameterization = Parameterization::kQuad;
  m.points = field.mesh.points;
  m.st = m.points;
  m.tensors = field.tensors;
  m.triangles = field.mesh.triangles;
  cells.cells.push_back(m);
  // Glyphs of varying shape and orientation, one per grid cell.
  std::vector<Ellipsoid> glyphs;
  const double step = 1.0 / grid;
  for (int j = 0; j < grid; ++j)
    for (int i = 0; i < grid; ++i) {
      const double angle = 0.37 * i + 0.11 * j;
      const double aniso = 0.3 + 0.7 * (i + j) / (2.0 * grid);
      Ellipsoid e;
      e.centre = {(i + 0.5) * step, (j + 0.5) * step, 0};
      e.axis[0] = {std::cos(angle), std::sin(angle), 0};
      e.axis[1] = {-std::sin(angle), std::cos(angle), 0};
      e.axis[2] = {0, 0, 1};
      e.radius[0] = 0.45 * step, e.radius[1] = 0.45 * step * aniso, e.radius[2] = 0.2 * step;
      e.tensor = {1 + aniso, 0, 1 - aniso};
      glyphs.push_back(e);
    }
  const EmbreeScene scene(cells, &glyphs);
  const PointLocator locator(field.mesh);
  const CameraFrame frame = CameraFrame::look_at({0.5, 0.5, 3}, {0.5, 0.5, 0}, {0, 1, 0});
  const Camera camera(OrthographicCamera(frame, 1.0, size, size), frame);
  Layer plain;
  plain.kind = LayerKind::kColor;
  plain.color.map = ColorMap::kGray;
  plain.color.auto_range = false;
  plain.color.lo = -2, plain.color.hi = 1;
  const std::vector<Layer> layers{plain};
  GlyphStyle style;
  style.color.auto_range = false;
  const RenderInputs inputs{scene, field, locator, camera, layers, 1.0, style};
  RenderSettings settings;
  settings.width = settings.height = size;
  settings.spp = spp;
  fmt::print("glyph_bench: {} glyphs, {}x{} pixels, {} spp, shaded, no shadows\n", glyphs.size(),
             size, size, spp);
  double first = 0;
  for (int threads : {1, 2}) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    tbb::task_arena arena(threads);
    double best = 1e300;
    for (int k = 0; k < 3; ++k) {
      const auto t0 = std::chrono::steady_clock::now();
      arena.execute([&] { render(inputs, settings, [](const FilmBand&) {}); });
      best = std::min(best,
                      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    fmt::print("  {} thread{}: {:.2f} s, peak RSS {:.0f} MB{}\n", threads, threads > 1 ? "s" : " ",
               best, static_cast<double>(usage.ru_maxrss) / 1024.0,
               threads == 1 ? "" : fmt::format(" ({:.2f}x of 1 thread)", first / best));
    if (threads == 1) first = best;
  }
  return 0;
}
