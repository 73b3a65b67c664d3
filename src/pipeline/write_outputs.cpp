#include "pipeline/write_outputs.h"

#include <fmt/core.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <memory>
#include <optional>
#include <set>

#include "core/atomic_file.h"
#include "core/check.h"
#include "core/error.h"
#include "core/file_names.h"
#include "core/output_kinds.h"
#include "field/local_origin.h"
#include "figure/annotation_overlay.h"
#include "figure/cairo_figure.h"
#include "output/exr_writer.h"
#include "output/preview_writer.h"
#include "pipeline/figure_outputs.h"
#include "post/post_render.h"

namespace tl {

namespace {

// The folder `file` goes into must exist and take new files; `file` must not be a folder.
void check_writable_place(const std::string& file) {
  namespace fs = std::filesystem;
  const fs::path path(file);
  const fs::path folder = path.parent_path().empty() ? fs::path(".") : path.parent_path();
  std::error_code ec;
  if (!fs::is_directory(folder, ec))
    throw InputError(file, "", "the folder " + folder.string() + " does not exist",
                     "create it first, or write elsewhere");
  if (::access(folder.c_str(), W_OK | X_OK) != 0)
    throw InputError(file, "", "the folder " + folder.string() + " is not writable",
                     "write elsewhere, or change its permissions");
  if (fs::is_directory(path, ec))
    throw InputError(file, "", "a folder has this name", "give a file name");
}

// The name that says which file a path is, whatever its spelling ("./a.png", "a.png").
std::string same_file_key(const std::string& file) {
  // Made absolute first: libstdc++'s weakly_canonical leaves a relative name of a file that
  // does not exist yet as it was.
  std::error_code ec;
  const std::filesystem::path absolute = std::filesystem::absolute(file).lexically_normal();
  const std::filesystem::path p = std::filesystem::weakly_canonical(absolute, ec);
  return ec ? absolute.string() : p.string();
}

}  // namespace

// What the image cannot show: a field isotropic everywhere has no principal directions.
std::string isotropy_note(const PreparedScene& prepared) {
  if (!prepared.isotropic_everywhere()) return "";
  return fmt::format(
      "the field is isotropic everywhere (largest lambda1 - lambda2 is {:.2g} "
      "lambda_ref): it has no principal directions; the directions patterns and "
      "glyphs draw are arbitrary",
      prepared.largest_relative_shear);
}

void check_output_names(const std::vector<std::string>& files, const std::string& where) {
  if (files.empty())
    throw InputError(where, "output.files", "nothing to write",
                     "give -o out.exr (or out.png), or list files in output.files");
  for (const std::string& o : files)
    if (!output_kind(o))
      throw InputError("", "-o " + o, "unknown output format", output_kinds_help());
  check_output_places(files);
}

void check_output_places(const std::vector<std::string>& files) {
  std::set<std::string> seen;
  for (const std::string& o : files) {
    if (!seen.insert(same_file_key(o)).second)
      throw InputError(o, "", "this file is named twice among the outputs",
                       "name each output once");
    check_writable_place(o);
  }
}

namespace {

// A raster page is drawn whole in memory: refused above the limit before the render.
void check_page_size(const FigureDoc& doc, const std::string& file, const SceneDesc& scene,
                     double max_page_pixels) {
  const OutputKind kind = *output_kind(file);
  if (kind == OutputKind::kPdf || kind == OutputKind::kSvg) return;
  const double w = page_pixels(doc.width, doc.dpi), h = page_pixels(doc.height, doc.dpi);
  if (w * h <= max_page_pixels) return;
  throw InputError(
      scene.path, "annotations",
      fmt::format("the page of {} is {:.0f}x{:.0f} pixels ({:.0f} x {:.0f} mm at {:.4g} dpi, "
                  "{:.1f} GB to draw), more than the limit {:.3g} pixels",
                  file, w, h, doc.width / 72 * 25.4, doc.height / 72 * 25.4, doc.dpi,
                  w * h * 4 / 1e9, max_page_pixels),
      "lower film.dpi or annotations.font_pt, write the page as PDF or SVG, or raise "
      "--max-page-pixels");
}

// The EXR's data channels are 32-bit floats: eigenvalues far beyond their range would be
// written as infinities (a field in 1e155) or zeros, silently. The colours, scaled by λ_ref,
// are fine at any scale.
void check_stresses_fit_data_channels(const PreparedScene& prepared) {
  const double lambda_ref = prepared.field_scale.lambda_ref;
  if (!(lambda_ref < 1e-30 || lambda_ref > 1e30)) return;
  throw InputError(prepared.scene.path, "film.data_channels",
                   fmt::format("the stresses are of the order of {:.3g} (lambda_ref), beyond "
                               "what the EXR's 32-bit data channels hold (1e-30 to 1e30): "
                               "lambda1, lambda2 and tau would be written as infinities or zeros",
                               lambda_ref),
                   "give the stresses in another unit (the field rescaled), or set "
                   "film.data_channels false");
}

// Streams the render into `sink`, through post-processing (blur, opacity) when the scene asks.
void render_scene(const PreparedScene& prepared, const RenderSettings& settings,
                  const RenderInputs& inputs, const BandSink& sink, const TileProgress& progress) {
  if (!prepared.blur && !prepared.opacity) {
    render(inputs, settings, sink, progress);  // streaming: bands go straight to the files
    return;
  }
  const BlurParams* blur = prepared.blur ? &*prepared.blur : nullptr;
  const OpacityParams* opacity = prepared.opacity ? &*prepared.opacity : nullptr;
  const PixelRect needed = post_render_window(settings, blur);
  const double bytes = static_cast<double>(needed.width()) * needed.height() * sizeof(FilmPixel);
  if (bytes > 6e9)
    throw InputError(
        prepared.scene.path, "post",
        fmt::format("blur and opacity hold the window in memory ({:.1f} GB here)", bytes / 1e9),
        "render the image in crops (--crop); blurred crops assemble exactly");
  render_with_post(inputs, settings, blur, opacity, sink, progress);
}

// What an EXR of this render says of itself: its windows, channels and compression, the
// render's identity and provenance, its camera in the field's own coordinates, the field's scale
// and plane, and the print resolution.
ExrHeader exr_header(const PreparedScene& prepared, const OutputRun& run,
                     const std::string& identity, const std::string& provenance) {
  const SceneDesc& scene = prepared.scene;
  const RenderSettings& settings = prepared.settings;
  ExrHeader h;
  h.width = settings.width, h.height = settings.height, h.window = settings.window;
  h.data_channels = scene.film.data_channels;
  if (h.data_channels && draws_trajectories(prepared.layers)) h.extra_channels = {"trajectory.id"};
  if (h.data_channels) h.scalar_channels = scene.film.scalar_channels;
  h.tile_size = settings.band_rows;
  h.compression = scene.output.compression;
  h.software = run.software;
  h.scene_hash = scene.hash;
  h.render_identity = identity;
  h.provenance = provenance;
  h.note = isotropy_note(prepared);
  // In the field's own coordinates, as the data channels and the plane frame are.
  h.world_to_camera =
      from_field_coordinates(prepared.camera.world_to_camera(), prepared.local_origin);
  h.world_to_ndc = from_field_coordinates(prepared.camera.world_to_ndc(), prepared.local_origin);
  h.samples_per_pixel = settings.spp;
  h.seed = settings.seed;
  h.lambda_ref = prepared.field_scale.lambda_ref;
  h.relative_shear_constant = prepared.field_scale.relative_shear_constant;
  h.stress_unit = scene.field.unit.empty() ? prepared.stages.field.unit : scene.field.unit;
  h.dpi = scene.film.dpi;
  const PlaneFrame& f = prepared.stages.field.frame;
  h.plane_frame = {f.origin.x, f.origin.y, f.origin.z, f.e1.x, f.e1.y,
                   f.e1.z,     f.e2.x,     f.e2.y,     f.e2.z};
  return h;
}

// Rows [y0, y1) of a film, as the renderer streams them.
FilmBand band_of(const FilmBand& film, int y0, int y1) {
  FilmBand band;
  band.rect = {film.rect.x0, y0, film.rect.x1, y1};
  band.pixels.assign(
      film.pixels.begin() + static_cast<std::ptrdiff_t>(film.index(film.rect.x0, y0)),
      film.pixels.begin() + static_cast<std::ptrdiff_t>(film.index(film.rect.x0, y0)) +
          static_cast<std::ptrdiff_t>(band.rect.width()) * (y1 - y0));
  return band;
}

// Copies each band into the window's film.
BandSink collect_into(FilmBand& film) {
  return [&film](const FilmBand& band) {
    for (int y = band.rect.y0; y < band.rect.y1; ++y)
      std::copy_n(&band.at(band.rect.x0, y), band.rect.width(), &film.at(film.rect.x0, y));
  };
}

}  // namespace

FilmBand render_to_memory(const PreparedScene& prepared, const TileProgress& progress,
                          double max_bytes) {
  const RenderSettings& settings = prepared.settings;
  const double bytes =
      static_cast<double>(settings.window.width()) * settings.window.height() * sizeof(FilmPixel);
  if (bytes > max_bytes)
    throw InputError(prepared.scene.path, "film",
                     fmt::format("the image held in memory would take {:.1f} GB (more than "
                                 "{:.1f} GB)",
                                 bytes / 1e9, max_bytes / 1e9),
                     "render it to files, or in crops (film.crop)");
  FilmBand film;
  film.rect = settings.window;
  film.pixels.resize(static_cast<std::size_t>(settings.window.width()) *
                     static_cast<std::size_t>(settings.window.height()));
  RenderSettings with_data = settings;
  with_data.data_channels = true;
  render_scene(prepared, with_data, prepared.inputs(), collect_into(film), progress);
  return film;
}

void write_outputs(const PreparedScene& prepared, const std::vector<std::string>& files,
                   const OutputRun& run) {
  check_output_names(files, prepared.scene.path);
  const std::string identity = render_identity(prepared);
  const std::string provenance = render_provenance(prepared, run.build);
  for (const std::string& o : files)  // left by a run of these outputs that was killed
    remove_stale_temporaries(std::filesystem::path(o).parent_path().string(), {o});
  DeferredCommits commits;  // all files take their names at the end, or none does
  const SceneDesc& scene = prepared.scene;
  const RenderSettings& settings = prepared.settings;
  std::vector<std::unique_ptr<ExrWriter>> exrs;
  std::vector<std::unique_ptr<PreviewWriter>> previews;
  std::vector<std::string> figures;
  for (const std::string& o : files) {
    if (is_figure_output(o, scene)) {
      figures.push_back(o);
    } else if (output_kind(o) == OutputKind::kExr) {
      if (scene.film.data_channels) check_stresses_fit_data_channels(prepared);
      exrs.push_back(
          std::make_unique<ExrWriter>(o, exr_header(prepared, run, identity, provenance)));
    } else {
      previews.push_back(std::make_unique<PreviewWriter>(o, settings.window, run.software,
                                                         scene.film.dpi, identity, provenance));
    }
  }
  // A figure's render leaves the topology and trajectory layers and cross glyphs out (they become
  // vector paths): it needs a render of its own when the scene has them and other files are
  // written too.
  const bool plain_files = !exrs.empty() || !previews.empty();
  const bool figure_render_differs =
      !figures.empty() && (has_vector_overlay(prepared.layers) || prepared.glyph_art);
  std::unique_ptr<FigureCanvas> canvas;
  std::optional<FigureDoc> doc;  // laid out first: its errors come before any long work
  if (!figures.empty() || (scene.output.annotations_in_exr && !exrs.empty()))
    doc = layout_figure(figure_content(prepared), scene.annotations);
  for (const std::string& f : figures) check_page_size(*doc, f, scene, run.max_page_pixels);
  if (!figures.empty()) canvas = std::make_unique<FigureCanvas>(settings.window, doc->paper);
  // The annotations burnt into the EXRs' colour (the previews stay the render).
  std::unique_ptr<AnnotationOverlay> burnt;
  if (scene.output.annotations_in_exr && !exrs.empty())
    burnt = std::make_unique<AnnotationOverlay>(*doc, "annotations", settings.window);
  const std::vector<PreparedLayer> figure_layers = layers_without_vector_overlays(prepared.layers);
  if (plain_files) {
    FilmBand annotated;
    const BandSink write = [&](const FilmBand& band) {
      if (burnt) {
        annotated = band;
        burnt->apply(annotated);
      }
      for (auto& w : exrs) w->write_band(burnt ? annotated : band);
      for (auto& w : previews) w->write_band(band);
      if (canvas && !figure_render_differs) canvas->write_band(band);
    };
    // The data channels are rendered only where something reads them: an EXR that stores them,
    // or the blur and opacity passes. Previews alone get colour only.
    RenderSettings plain_settings = settings;
    plain_settings.data_channels =
        (!exrs.empty() && scene.film.data_channels) || prepared.blur || prepared.opacity;
    if (run.rendered) {
      TL_CHECK(run.rendered->rect == settings.window, "a render given is of this window");
      for (int y0 = settings.window.y0; y0 < settings.window.y1; y0 += settings.band_rows)
        write(band_of(*run.rendered, y0, std::min(settings.window.y1, y0 + settings.band_rows)));
    } else {
      render_scene(prepared, plain_settings, prepared.inputs(), write, run.progress);
    }
  }
  if (canvas && (figure_render_differs || !plain_files)) {
    RenderInputs inputs = prepared.inputs();
    const RenderInputs without{
        inputs.scene,       inputs.field,       inputs.locator,
        inputs.camera,      figure_layers,      inputs.relative_shear_constant,
        inputs.glyph_style, inputs.phase_major, inputs.phase_minor};
    RenderSettings colour_only = settings;  // a figure shows colour
    colour_only.data_channels = prepared.blur || prepared.opacity;
    render_scene(
        prepared, colour_only, without, [&](const FilmBand& band) { canvas->write_band(band); },
        run.progress);
  }
  for (auto& w : exrs) w->commit();
  for (auto& w : previews) w->commit();
  for (const std::string& f : figures) write_figure(f, *doc, *canvas, run.software);
  commits.commit();
}

}  // namespace tl
