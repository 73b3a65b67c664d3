// tensorloom render — a scene file to EXR (colour and data channels) and/or a PNG/TIFF preview.
//   tensorloom render SCENE.json [-o out.exr] [-o out.png] [--threads N] [--spp N]
//                     [--size WxH] [--crop x0,y0,x1,y1] [--set key.path=value]… [--quiet]
//                     [--cache-dir DIR] [--no-cache]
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
#include "app/pipeline.h"
#include "core/error.h"
#include "core/file_names.h"
#include "core/interrupt.h"
#include "output/exr_writer.h"
#include "output/preview_writer.h"
#include "post/post_render.h"
#include "render/renderer.h"
#include "scene/camera_setup.h"
#include "scene/color_ranges.h"
#include "scene/scene_file.h"
#include "sources/read_field.h"

namespace tl {
namespace {

// "W x H" → film.width / film.height overrides.
std::vector<std::string> size_overrides(const std::string& size) {
  const std::size_t x = size.find('x');
  const auto whole = [](const std::string& s) {
    return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
  };
  if (x == std::string::npos || !whole(size.substr(0, x)) || !whole(size.substr(x + 1)))
    throw InputError("", "--size '" + size + "'", "expected WxH in pixels",
                     "e.g. --size 1920x1080");
  return {"film.width=" + size.substr(0, x), "film.height=" + size.substr(x + 1)};
}

std::string seconds_text(double s) {
  return s < 60 ? fmt::format("{:.1f} s", s)
                : fmt::format("{}:{:02d} min", int(s) / 60, int(s) % 60);
}

}  // namespace

void register_render_command(CLI::App& app) {
  struct State {
    std::string scene, size, crop, cache_dir;
    std::vector<std::string> outputs, sets;
    int threads = 0, spp = 0;
    double max_pixels = 2.2e9, max_samples = 1e11;
    bool quiet = false, no_cache = false;
  };
  auto st = std::make_shared<State>();
  CLI::App* cmd = app.add_subcommand("render", "Render a scene file to EXR and/or PNG/TIFF");
  cmd->add_option("scene", st->scene, "The scene (JSON; see scenes/default.json)")->required();
  cmd->add_option("-o,--output", st->outputs,
                  "Output file(s): .exr (colour and data), .png or .tif (preview); repeatable "
                  "(default: the scene's output.files)");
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
  cmd->callback([st] {
    const auto t0 = std::chrono::steady_clock::now();
    const auto elapsed = [&] {
      return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    };
    std::unique_ptr<tbb::global_control> threads;
    if (st->threads > 0)
      threads = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                      st->threads);
    std::vector<std::string> overrides = st->sets;
    if (st->spp > 0) overrides.push_back("film.spp=" + std::to_string(st->spp));
    if (!st->size.empty())
      for (const auto& o : size_overrides(st->size)) overrides.push_back(o);
    if (!st->crop.empty()) overrides.push_back("film.crop=[" + st->crop + "]");
    SceneDesc scene = load_scene_file(st->scene, overrides);

    const std::vector<std::string> outputs = st->outputs.empty() ? scene.output.files : st->outputs;
    if (outputs.empty())
      throw InputError(st->scene, "output.files", "nothing to write",
                       "give -o out.exr (or out.png), or list files in output.files");
    for (const std::string& o : outputs)
      if (lowercase_extension(o) != ".exr" && !PreviewWriter::handles(o))
        throw InputError("", "-o " + o, "unknown output format",
                         "use .exr (colour and data), .png or .tif (preview)");

    const TensorField2 field = scene.field.file.empty()
                                   ? make_builtin_field(scene.field.builtin)
                                   : read_tensor_field(scene.field.file, {scene.field.array});
    const Framing framing = frame_scene(scene, field);  // checks the crop before any long work
    // Limits checked before any long work (bands keep memory bounded whatever the size, but
    // time grows with it).
    const double pixels = static_cast<double>(framing.width) * framing.height;
    const double samples = static_cast<double>(framing.window.width()) * framing.window.height() *
                           (scene.film.spp + (scene.film.spp > 1));
    if (pixels > st->max_pixels)
      throw InputError(st->scene, "film",
                       fmt::format("the image has {}x{} = {:.3g} pixels, more than the limit "
                                   "{:.3g}",
                                   framing.width, framing.height, pixels, st->max_pixels),
                       "raise it with --max-pixels, or make the image smaller");
    if (samples > st->max_samples)
      throw InputError(st->scene, "film.spp",
                       fmt::format("{:.3g} samples to trace, more than the limit {:.3g}", samples,
                                   st->max_samples),
                       "raise it with --max-samples, or lower spp or the size");
    resolve_color_ranges(scene.layers, field, scene.segmentation.relative_shear_constant);
    const bool terminal = !st->quiet && ::isatty(2);
    PipelineOptions options;
    options.cache_dir = st->cache_dir.empty() ? scene.output.cache_dir : st->cache_dir;
    options.use_cache = !st->no_cache;
    options.progress = terminal;
    options.start = t0;
    Prepared prepared = prepare_segmentation(field, scene.segmentation, options);
    prepare_cells(prepared, field, scene.cells, options);
    const double seconds_prepare = elapsed();

    const PointLocator locator(field.mesh);
    std::vector<Ellipsoid> glyphs;
    GlyphStyle glyph_style;
    if (scene.glyphs) {
      glyphs = place_glyphs(field, locator, *prepared.cells, scene.glyphs->placement);
      glyph_style = scene.glyphs->style;
      resolve_color_range(glyph_style.color, field, scene.segmentation.relative_shear_constant);
    }
    for (Layer& layer : scene.layers)
      if (layer.kind == LayerKind::kTopology)
        prepare_topology(layer.topology, *prepared.segmentation, *prepared.cells);
    const EmbreeScene embree(*prepared.cells, &glyphs);
    const RenderInputs inputs{embree,       field,
                              locator,      framing.camera,
                              scene.layers, scene.segmentation.relative_shear_constant,
                              glyph_style};
    RenderSettings settings;
    settings.width = framing.width;
    settings.height = framing.height;
    settings.window = framing.window;
    settings.spp = scene.film.spp;
    settings.seed = scene.film.seed;
    settings.tile = scene.film.tile;
    settings.tracer = scene.film.tracer;
    settings.background = scene.film.background;
    settings.band_rows = 64;  // = the EXR tile size
    settings.cancel = &interrupt_flag();

    const std::string software = std::string("tensorloom ") + TENSORLOOM_VERSION;
    Imf::setGlobalThreadCount(
        static_cast<int>(st->threads > 0 ? st->threads : tbb::info::default_concurrency()));
    std::vector<std::unique_ptr<ExrWriter>> exrs;
    std::vector<std::unique_ptr<PreviewWriter>> previews;
    for (const std::string& o : outputs) {
      if (lowercase_extension(o) == ".exr") {
        ExrHeader h;
        h.width = framing.width, h.height = framing.height, h.window = framing.window;
        h.data_channels = scene.film.data_channels;
        h.tile_size = settings.band_rows;
        h.compression = scene.output.compression;
        h.software = software;
        h.scene_hash = scene.hash;
        h.world_to_camera = framing.camera.world_to_camera();
        h.world_to_ndc = framing.camera.world_to_ndc();
        h.samples_per_pixel = scene.film.spp;
        h.seed = scene.film.seed;
        exrs.push_back(std::make_unique<ExrWriter>(o, h));
      } else {
        previews.push_back(std::make_unique<PreviewWriter>(o, framing.window, software));
      }
    }
    const double render_start = elapsed();
    const BandSink write = [&](const FilmBand& band) {
      for (auto& w : exrs) w->write_band(band);
      for (auto& w : previews) w->write_band(band);
    };
    const TileProgress progress = [&](int done, int total) {
      if (!terminal) return;
      const double s = elapsed() - render_start;
      const double eta = done > 0 ? s * (total - done) / done : 0;
      fmt::print(stderr, "\r\033[K[render] tiles {}/{}  {}  ETA {}", done, total, seconds_text(s),
                 seconds_text(eta));
      std::fflush(stderr);
    };
    if (!scene.post.blur && !scene.post.opacity) {
      render(inputs, settings, write, progress);  // streaming: bands go straight to the files
    } else {
      const double A = scene.segmentation.relative_shear_constant;
      std::optional<BlurParams> blur = scene.post.blur;
      std::optional<OpacityParams> opacity = scene.post.opacity;
      if (blur) resolve_weight_range(blur->weight, field, A);
      if (opacity) resolve_weight_range(opacity->weight, field, A);
      const PixelRect needed = post_render_window(settings, blur ? &*blur : nullptr);
      const double bytes =
          static_cast<double>(needed.width()) * needed.height() * sizeof(FilmPixel);
      if (bytes > 6e9)
        throw InputError(
            scene.path, "post",
            fmt::format("blur and opacity hold the window in memory ({:.1f} GB here)", bytes / 1e9),
            "render the image in crops (--crop); blurred crops assemble exactly");
      render_with_post(inputs, settings, blur ? &*blur : nullptr, opacity ? &*opacity : nullptr,
                       write, progress);
    }
    if (terminal) fmt::print(stderr, "\r\033[K");
    for (auto& w : exrs) w->commit();
    for (auto& w : previews) w->commit();
    if (st->quiet) return;
    const PixelRect& w = framing.window;
    fmt::print("{}: {} cells, {} triangles, {} glyphs{}\n", field.origin,
               prepared.cells->cells.size(), embree.triangle_count(), glyphs.size(),
               prepared.cells_from_cache ? " (from cache)"
                                         : fmt::format(" (prepared in {:.2f} s)", seconds_prepare));
    fmt::print("  image     {}x{}{}, {} spp, seed {}\n", framing.width, framing.height,
               w == PixelRect{0, 0, framing.width, framing.height}
                   ? std::string()
                   : fmt::format(", crop [{},{},{},{}]", w.x0, w.y0, w.x1, w.y1),
               settings.spp, settings.seed);
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    fmt::print("  rendered  in {:.2f} s; peak memory {:.0f} MB\n", elapsed() - render_start,
               static_cast<double>(usage.ru_maxrss) / 1024.0);
    for (const std::string& o : outputs) fmt::print("  wrote     {}\n", o);
  });
}

}  // namespace tl
