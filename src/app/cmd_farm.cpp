// tensorloom farm / assemble — one render as many crop tasks (a Slurm job array, or a local
// loop) and the crops assembled into the image the single-process render would have written.
//   tensorloom farm SCENE.json --tasks N --out DIR [-o out.exr] [-o out.png] [--set k=v]…
//                  [--spp N] [--size WxH] [--threads N] [--cache-dir DIR]
//   tensorloom assemble DIR [-o out.exr] [-o out.png]
// (pipeline/farm.h says what DIR holds and why the result is bit-identical.)
#include <OpenEXR/ImfThreading.h>
#include <sys/resource.h>
#include <tbb/info.h>

#include <fmt/core.h>
#include <chrono>
#include <filesystem>
#include <memory>

#include "app/commands.h"
#include "app/scene_overrides.h"
#include "core/error.h"
#include "core/file_names.h"
#include "pipeline/farm.h"
#include "pipeline/prepared_scene.h"
#include "scene/scene_file.h"

namespace fs = std::filesystem;

namespace tl {
namespace {

double peak_memory_mb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;
}

}  // namespace

void register_farm_commands(CLI::App& app) {
  struct State {
    std::string scene, out, size, cache_dir, dir;
    std::vector<std::string> outputs, sets, assemble_outputs;
    int tasks = 0, spp = 0, threads = 0;
    bool quiet = false;
  };
  auto st = std::make_shared<State>();
  CLI::App* farm = app.add_subcommand(
      "farm", "Split a render into crop tasks: a Slurm job array and a local script");
  farm->add_option("scene", st->scene, "The scene (JSON)")->required();
  farm->add_option("--tasks", st->tasks, "How many crops (strips of whole 64-row bands)")
      ->required()
      ->check(CLI::Range(1, 100000));
  farm->add_option("--out", st->out, "The farm folder (manifest, scripts, crops, logs)")
      ->required();
  farm->add_option("-o,--output", st->outputs,
                   "What the assembly writes: .exr, .png, .tif (default: the scene's "
                   "output.files; relative names land in the farm folder)");
  farm->add_option("--set", st->sets, "Override a scene key: key.path=value (repeatable)");
  farm->add_option("--spp", st->spp, "Samples per pixel (film.spp)")->check(CLI::Range(1, 65536));
  farm->add_option("--size", st->size, "Image size WxH (film.width, film.height)");
  farm->add_option("--threads", st->threads, "Threads per task (0: all the task's cores)")
      ->check(CLI::Range(0, 1024));
  farm->add_option("--cache-dir", st->cache_dir,
                   "The stage cache the tasks share (default: DIR/cache), warmed here");
  farm->add_flag("-q,--quiet", st->quiet, "Print nothing on success");
  farm->callback([st] {
    const std::vector<std::string> overrides = scene_overrides(st->sets, st->spp, st->size, "");
    const SceneDesc scene = load_scene_file(st->scene, overrides);
    if (scene.film.crop)
      throw InputError(st->scene, "film.crop", "a farm splits the whole image into crops itself",
                       "remove film.crop (render a crop with tensorloom render --crop)");
    // Each task would draw the legend and title on its own crop (clipped, once per crop).
    if (scene.output.annotations_in_exr)
      throw InputError(st->scene, "output.annotations_in_exr",
                       "annotations are drawn on the whole image, not on a farm's crops",
                       "farm the scene without annotations_in_exr and render the figure pages "
                       "(PDF/SVG) from the scene");
    const std::vector<std::string> outputs =
        assembly_outputs(st->outputs.empty() ? scene.output.files : st->outputs, st->scene,
                         scene.annotations.has_value());
    FarmManifest m;
    m.scene = fs::absolute(st->scene).lexically_normal().string();
    m.overrides = overrides;
    m.tensorloom = fs::read_symlink("/proc/self/exe").string();
    m.cache_dir =
        fs::absolute(st->cache_dir.empty() ? (fs::path(st->out) / "cache").string() : st->cache_dir)
            .lexically_normal()
            .string();
    m.threads = st->threads;
    m.outputs = outputs;
    // The stages before rendering run here once, into the shared cache: tasks only render.
    PipelineOptions options;
    options.cache_dir = m.cache_dir;
    const std::unique_ptr<PreparedScene> prepared = prepare_scene(scene, options);
    m.width = prepared->settings.width, m.height = prepared->settings.height;
    m.band_rows = prepared->settings.band_rows;
    m.scene_hash = scene.hash;
    m.render_identity = render_identity(*prepared);
    m.crops = farm_crops(m.width, m.height, st->tasks, m.band_rows);
    const int stale = write_farm(st->out, m);
    if (st->quiet) return;
    if (stale > 0)
      fmt::print("{}: removed {} crop files of the farm written here before\n", st->out, stale);
    fmt::print("{}: {}x{} in {} crops of {} rows (bands of {})\n", st->scene, m.width, m.height,
               m.crops.size(), m.crops[0].height(), m.band_rows);
    fmt::print("  cache     {} (warm)\n", m.cache_dir);
    fmt::print("  on Slurm  {}/submit.sh\n", st->out);
    fmt::print("  locally   {}/run-local.sh [jobs]\n", st->out);
  });

  CLI::App* assemble =
      app.add_subcommand("assemble", "Assemble a farm's crops into the final image");
  assemble->add_option("dir", st->dir, "The farm folder")->required();
  assemble->add_option("-o,--output", st->assemble_outputs,
                       "Output file(s) (default: the manifest's; relative: in the folder)");
  assemble->add_flag("-q,--quiet", st->quiet, "Print nothing on success");
  assemble->callback([st] {
    const auto t0 = std::chrono::steady_clock::now();
    const FarmManifest m = read_farm_manifest(st->dir);
    const std::vector<std::string> outputs =
        st->assemble_outputs.empty() ? m.outputs : st->assemble_outputs;
    Imf::setGlobalThreadCount(static_cast<int>(tbb::info::default_concurrency()));
    const AssemblyReport r =
        assemble_farm(st->dir, m, outputs, std::string("tensorloom ") + TENSORLOOM_VERSION);
    if (st->quiet) return;
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    fmt::print("{}: {} crops, {} bands of at most {:.1f} MB, in {}; peak memory {:.0f} MB\n",
               st->dir, m.crops.size(), r.bands, static_cast<double>(r.band_bytes) / 1e6,
               seconds_text(s), peak_memory_mb());
    for (const std::string& o : outputs)
      fmt::print("  wrote     {}\n",
                 fs::path(o).is_absolute() ? o : (fs::path(st->dir) / o).string());
  });
}

}  // namespace tl
