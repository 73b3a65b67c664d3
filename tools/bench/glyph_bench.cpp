// glyph_bench — analytic ellipsoid glyphs: 4 096 glyphs on a 64 × 64 grid over a plain
// background, 2048², 4 spp, shaded (diffuse + headlight + ambient), no shadows; 1 and 2 threads.
//
//   build/tools/bench/glyph_bench [size=2048] [grid=64] [spp=4] [threads=0] [data=1]
//
// data 1 renders the data channels too (an EXR's render: a fifth ray per pixel at 4 spp through
// its centre), data 0 colour only (a preview's render, and what teem's image holds: colour and
// depth).
// threads 0: renders with 1 and 2 threads, prints wall time (best of three) and the process's
// peak RSS. threads N > 0: one render with N threads, for timing the whole process against
// teem's `tend glyph -rt` at the same glyphs, pixels, samples and threads — the glyph tensors
// as an NRRD and the teem command are written by tools/bench/teem_glyphs.py (docs/performance.md).
#include <sys/resource.h>
#include <tbb/global_control.h>
#include <tbb/task_arena.h>

#include <fmt/core.h>

#include <chrono>
#include <cmath>
#include <string>
#include "common/bench_args.h"

#include "pipeline/prepared_scene.h"

int main(int argc, char** argv) {
  using namespace tl;
  const BenchArgs args(argc, argv, "glyph_bench [size=2048] [grid=64] [spp=4] [threads=0] [data=1]",
                       "grid x grid shaded ellipsoids on a plane, size^2 pixels, 1 and 2 threads");
  const int size = args.integer(1, 2048, 16, 65536);
  const int grid = args.integer(2, 64, 1, 1024);
  const int spp = args.integer(3, 4, 1, 4096);
  const int only_threads = args.integer(4, 0, 0, 1024);
  const bool data = args.integer(5, 1, 0, 1) == 1;
  // The plain background: one square cell [0, 1]² with an isotropic tensor.
  StageResults stages;
  TensorField2& field = stages.field;
  field.mesh.points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  field.mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
  field.tensors.assign(4, SymTensor2{1, 0, 1});
  CellMesh m;
  m.parameterization = Parameterization::kQuad;
  m.points = field.mesh.points;
  m.st = m.points;
  m.tensors = field.tensors;
  m.triangles = field.mesh.triangles;
  stages.cells.cells.push_back(m);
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
  stages.glyphs = glyphs;
  // The scene around them, assembled by the pipeline stage as the command line does.
  SceneDesc desc;
  desc.camera.eye = Vec3{0.5, 0.5, 3};
  desc.camera.target = Vec3{0.5, 0.5, 0};
  desc.camera.width = 1.0;
  desc.film.width = desc.film.height = size;
  desc.film.spp = spp;
  ScalarColorLayer plain;
  plain.map = ColorMap::kGray;
  plain.auto_range = false;
  plain.lo = -2, plain.hi = 1;
  Layer background;
  background.kind = plain;
  desc.layers = {background};
  desc.glyphs.emplace();
  desc.glyphs->style.color.auto_range = false;
  const std::unique_ptr<PreparedScene> prepared = assemble_scene(desc, std::move(stages));
  const RenderInputs inputs = prepared->inputs();
  RenderSettings settings = prepared->settings;
  settings.cancel = nullptr;
  settings.data_channels = data;
  fmt::print("glyph_bench: {} glyphs, {}x{} pixels, {} spp, shaded, no shadows, {}\n",
             glyphs.size(), size, size, spp, data ? "colour and data" : "colour only");
  if (only_threads > 0) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, only_threads);
    tbb::task_arena arena(only_threads);
    const auto t0 = std::chrono::steady_clock::now();
    arena.execute([&] { render(inputs, settings, [](const FilmBand&) {}); });
    fmt::print("  {} threads: {:.2f} s (one render)\n", only_threads,
               std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    return 0;
  }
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
