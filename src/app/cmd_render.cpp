// tensorloom render — a scene file to EXR (colour and data channels) and/or a PNG/TIFF preview.
//   tensorloom render SCENE.json [-o out.exr] [-o out.png] [--threads N] [--spp N]
//                     [--size WxH] [--crop x0,y0,x1,y1] [--set key.path=value]… [--quiet]
//                     [--cache-dir DIR] [--no-cache]
//   tensorloom render --from IMAGE.exr [-o out.exr] …   the render IMAGE.exr records, again
// The options are shorthands for scene keys (--spp N is --set film.spp=N) and are applied on
// top of the file, so they are validated like it. Outputs appear under their names only when
// complete.
#include <OpenEXR/ImfThreading.h>
#include <sys/resource.h>
#include <tbb/global_control.h>
#include <tbb/info.h>
#include <unistd.h>

#include <fmt/core.h>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "app/commands.h"
#include "app/scene_overrides.h"
#include "core/error.h"
#include "core/output_kinds.h"
#include "field/field_summary.h"
#include "output/exr_reader.h"
#include "pipeline/prepared_scene.h"
#include "pipeline/write_outputs.h"
#include "scene/scene_file.h"

namespace tl {
namespace {

// What was rendered, from what, at which scale, and into which files.
void print_summary(const PreparedScene& prepared, const std::vector<std::string>& outputs,
                   double seconds_rendered) {
  const SceneDesc& scene = prepared.scene;
  const RenderSettings& settings = prepared.settings;
  const PixelRect& w = settings.window;
  fmt::print("{}: {} cells, {} triangles, {} glyphs{}\n", prepared.stages.field.origin,
             prepared.stages.cells.cells.size(), prepared.embree->triangle_count(),
             prepared.glyphs.size(),
             // Both stages read back: one recomputed (a torn cache file) is not "from cache".
             prepared.stages.segmentation_from_cache && prepared.stages.cells_from_cache
                 ? " (from cache)"
                 : fmt::format(" (prepared in {:.2f} s)", prepared.seconds_prepare));
  fmt::print("  image     {}x{}{}, {} spp, seed {}\n", settings.width, settings.height,
             w == PixelRect{0, 0, settings.width, settings.height}
                 ? std::string()
                 : fmt::format(", crop [{},{},{},{}]", w.x0, w.y0, w.x1, w.y1),
             settings.spp, settings.seed);
  for (const std::string& note : prepared.stages.field.notes) fmt::print("  field     {}\n", note);
  for (const std::string& note : prepared.phase_notes) fmt::print("  phase     {}\n", note);
  // The scene's unit, else the one the field's file names.
  const std::string& unit =
      scene.field.unit.empty() ? prepared.stages.field.unit : scene.field.unit;
  fmt::print("  scale     {}\n", describe_field_scale(prepared.field_scale, unit));
  // τ_R over the field's vertices with that A: the range `info` prints for the same file.
  const FieldSummary vertices =
      summarize(prepared.stages.field, prepared.field_scale.relative_shear_constant);
  fmt::print("  tauR      [{:.4g}, {:.4g}] at the vertices (with that A, as info prints it)\n",
             vertices.tau_r.min, vertices.tau_r.max);
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  fmt::print("  rendered  in {:.2f} s; peak memory {:.0f} MB\n", seconds_rendered,
             static_cast<double>(usage.ru_maxrss) / 1024.0);
  for (const std::string& o : outputs) fmt::print("  wrote     {}\n", o);
}

// The scene an EXR's provenance records (pipeline/provenance.h), with what has changed since
// said on stderr; no overrides (the scene recorded is the one rendered, after its own).
SceneDesc recorded_scene(const std::string& image, const std::vector<std::string>& overrides,
                         bool quiet) {
  if (!overrides.empty())
    throw InputError("", "--from", "the recorded scene is rendered as it was",
                     "drop --set, --spp, --size and --crop, or render the scene file itself");
  if (output_kind(image) != OutputKind::kExr)
    throw InputError(image, "--from", "re-renders from an EXR's provenance",
                     "give the EXR the render wrote");
  const RecordedRender r =
      recorded_render(image, ExrReader(image).header().provenance, this_build());
  for (const std::string& change : r.changes)
    fmt::print(stderr, "tensorloom: warning: {}: the bits may differ\n", change);
  if (!quiet && r.changes.empty())
    fmt::print("{}: inputs and build as recorded: the same bits expected\n", image);
  return r.scene;
}

}  // namespace

void register_render_command(CLI::App& app) {
  struct State {
    std::string scene, size, crop, cache_dir, from;
    std::vector<std::string> outputs, sets;
    int threads = 0, spp = 0;
    double max_pixels = 2.2e9, max_samples = 1e11, max_page_pixels = OutputRun{}.max_page_pixels;
    bool quiet = false, no_cache = false;
  };
  auto st = std::make_shared<State>();
  CLI::App* cmd = app.add_subcommand("render", "Render a scene file to EXR and/or PNG/TIFF");
  cmd->add_option("scene", st->scene,
                  "The scene (JSON; see scenes/default.json), or a field file: rendered as "
                  "relative shear beneath the major stripes, to NAME.exr and NAME.png");
  cmd->add_option("--from", st->from,
                  "Render again what an EXR records (its scene as resolved), saying which input "
                  "or build changed since")
      ->excludes(cmd->get_option("scene"));
  cmd->add_option("-o,--output", st->outputs,
                  std::string("Output file(s), repeatable (default: the scene's output.files): ") +
                      output_kinds_help());
  cmd->add_option("--threads", st->threads, "Worker threads (0: all cores)")
      ->check(CLI::Range(0, 1024));
  cmd->add_option("--spp", st->spp, "Samples per pixel (film.spp)")->check(CLI::Range(1, 65536));
  cmd->add_option("--size", st->size, "Image size WxH (film.width, film.height)");
  cmd->add_option("--crop", st->crop,
                  "Render only pixels [x0,x1) x [y0,y1] of the full image (film.crop)");
  cmd->add_option("--set", st->sets, "Override a scene key: key.path=value (repeatable)");
  cmd->add_option("--cache-dir", st->cache_dir, "Where segmentations are cached");
  cmd->add_flag("--no-cache", st->no_cache, "Neither read nor write the cache");
  cmd->add_flag("-q,--quiet", st->quiet, "Print nothing on success");
  cmd->add_option("--max-pixels", st->max_pixels,
                  "Refuse images with more pixels than this (the full image, not the crop)")
      ->capture_default_str();
  cmd->add_option("--max-samples", st->max_samples,
                  "Refuse renders of more samples than this (window pixels x spp)")
      ->capture_default_str();
  cmd->add_option("--max-page-pixels", st->max_page_pixels,
                  "Refuse PNG/TIFF figure pages of more pixels than this (drawn whole in memory)")
      ->capture_default_str();
  cmd->callback([st] {
    const auto t0 = std::chrono::steady_clock::now();
    const auto elapsed = [&] {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    };
    std::unique_ptr<tbb::global_control> threads;
    if (st->threads > 0)
      threads = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                      st->threads);
    const std::vector<std::string> overrides =
        scene_overrides(st->sets, st->spp, st->size, st->crop);
    if (st->scene.empty() && st->from.empty())
      throw InputError("", "render", "nothing to render", "name a scene file, or --from IMAGE.exr");
    const SceneDesc scene = !st->from.empty() ? recorded_scene(st->from, overrides, st->quiet)
                            : looks_like_scene_file(st->scene)
                                ? load_scene_file(st->scene, overrides)
                                : scene_for_field_file(st->scene, overrides);
    const std::vector<std::string> outputs = st->outputs.empty() ? scene.output.files : st->outputs;
    check_output_names(outputs, st->from.empty() ? st->scene : st->from);
    for (const std::string& o : outputs)
      if (!st->from.empty() && std::filesystem::exists(o) &&
          std::filesystem::equivalent(o, st->from))
        throw InputError(st->from, "-o " + o, "would write over the file it renders again",
                         "name another output with -o");

    const bool terminal = !st->quiet && ::isatty(2);
    PipelineOptions options;
    options.cache_dir = st->cache_dir.empty() ? scene.output.cache_dir : st->cache_dir;
    options.use_cache = !st->no_cache;
    options.cache_limit_bytes = scene.output.cache_limit_mb * 1e6;
    options.progress = terminal;
    options.start = t0;
    const std::unique_ptr<PreparedScene> prepared =
        prepare_scene(scene, options, RenderLimits{st->max_pixels, st->max_samples});
    if (const std::string note = isotropy_note(*prepared); !note.empty())
      fmt::print(stderr, "tensorloom: warning: {}\n", note);

    Imf::setGlobalThreadCount(
        static_cast<int>(st->threads > 0 ? st->threads : tbb::info::default_concurrency()));
    const double render_start = elapsed();
    OutputRun run;
    run.software = std::string("tensorloom ") + TENSORLOOM_VERSION;
    run.build = this_build();
    run.max_page_pixels = st->max_page_pixels;
    run.progress = [&](int done, int total) {
      if (!terminal) return;
      const double s = elapsed() - render_start;
      const double eta = done > 0 ? s * (total - done) / done : 0;
      fmt::print(stderr, "\r\033[K[render] tiles {}/{}  {}  ETA {}", done, total, seconds_text(s),
                 seconds_text(eta));
      std::fflush(stderr);
    };
    write_outputs(*prepared, outputs, run);
    if (terminal) fmt::print(stderr, "\r\033[K");
    if (st->quiet) return;
    print_summary(*prepared, outputs, elapsed() - render_start);
  });
}

}  // namespace tl
