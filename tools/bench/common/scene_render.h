// scene_render.h — a scene file rendered in memory at a given width and spp, through the same
// pipeline calls the command line uses (no cache, no crop): what the measuring programs
// (seam_bench, encoding_report) read their figures from.
//
//   const SceneRender r = render_scene_file("scenes/fig4a-major-even.json", 1024, 4, {});
//   r.film.at(x, y) ...   r.prepared->field_scale ...
#pragma once

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "common/bench_args.h"
#include "pipeline/prepared_scene.h"
#include "scene/scene_file.h"

namespace tl {

struct SceneRender {
  SceneDesc scene;
  std::unique_ptr<PreparedScene> prepared;
  FilmBand film;
  int width = 0, height = 0;
};

// The arguments every measuring program takes: scene.json [size=1024] [spp=4] [key.path=value
// ...]; without a scene the usage and exit status 2.
struct SceneRenderArgs {
  std::string path;
  int size = 1024, spp = 4;
  std::vector<std::string> overrides;
};

inline SceneRenderArgs scene_render_args(const BenchArgs& args, int argc, char** argv,
                                         const char* usage) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s\n", usage);
    std::exit(2);
  }
  SceneRenderArgs a;
  a.path = argv[1];
  a.size = args.integer(2, 1024, 16, 16384);
  a.spp = args.integer(3, 4, 1, 4096);
  for (int i = 4; i < argc; ++i) a.overrides.push_back(argv[i]);
  return a;
}

inline SceneRender render_scene_file(const std::string& path, int width, int spp,
                                     const std::vector<std::string>& overrides) {
  SceneRender r;
  r.scene = load_scene_file(path, overrides);
  r.scene.film.width = width;
  r.scene.film.height = 0;
  r.scene.film.spp = spp;
  r.scene.film.crop.reset();
  PipelineOptions options;
  options.use_cache = false;
  r.prepared = prepare_scene(r.scene, options, RenderLimits{});
  RenderSettings settings = r.prepared->settings;
  settings.cancel = nullptr;
  r.film = render_window(r.prepared->inputs(), settings);
  r.width = settings.width, r.height = settings.height;
  return r;
}

}  // namespace tl
