#include "pipeline/write_outputs.h"

#include <fmt/core.h>

#include <memory>
#include <optional>

#include "core/error.h"
#include "core/file_names.h"
#include "core/output_kinds.h"
#include "figure/annotation_overlay.h"
#include "output/exr_writer.h"
#include "output/preview_writer.h"
#include "pipeline/figure_outputs.h"
#include "post/post_render.h"

namespace tl {

void check_output_names(const std::vector<std::string>& files, const std::string& where) {
  if (files.empty())
    throw InputError(where, "output.files", "nothing to write",
                     "give -o out.exr (or out.png), or list files in output.files");
  for (const std::string& o : files)
    if (!output_kind(o))
      throw InputError("", "-o " + o, "unknown output format", output_kinds_help());
}

namespace {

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

}  // namespace

void write_outputs(const PreparedScene& prepared, const std::vector<std::string>& files,
                   const OutputRun& run) {
  check_output_names(files, prepared.scene.path);
  const SceneDesc& scene = prepared.scene;
  const RenderSettings& settings = prepared.settings;
  std::vector<std::unique_ptr<ExrWriter>> exrs;
  std::vector<std::unique_ptr<PreviewWriter>> previews;
  std::vector<std::string> figures;
  for (const std::string& o : files) {
    if (is_figure_output(o, scene)) {
      figures.push_back(o);
    } else if (output_kind(o) == OutputKind::kExr) {
      ExrHeader h;
      h.width = settings.width, h.height = settings.height, h.window = settings.window;
      h.data_channels = scene.film.data_channels;
      h.tile_size = settings.band_rows;
      h.compression = scene.output.compression;
      h.software = run.software;
      h.scene_hash = scene.hash;
      h.world_to_camera = prepared.camera.world_to_camera();
      h.world_to_ndc = prepared.camera.world_to_ndc();
      h.samples_per_pixel = settings.spp;
      h.seed = settings.seed;
      h.lambda_ref = prepared.field_scale.lambda_ref;
      h.relative_shear_constant = prepared.field_scale.relative_shear_constant;
      h.stress_unit = scene.field.unit.empty() ? prepared.stages.field.unit : scene.field.unit;
      h.dpi = scene.film.dpi;
      const PlaneFrame& f = prepared.stages.field.frame;
      h.plane_frame = {f.origin.x, f.origin.y, f.origin.z, f.e1.x, f.e1.y,
                       f.e1.z,     f.e2.x,     f.e2.y,     f.e2.z};
      exrs.push_back(std::make_unique<ExrWriter>(o, h));
    } else {
      previews.push_back(
          std::make_unique<PreviewWriter>(o, settings.window, run.software, scene.film.dpi));
    }
  }
  // A figure's render leaves the topology layers out (they become vector paths): it needs a
  // render of its own when the scene has them and other files are written too.
  const bool plain_files = !exrs.empty() || !previews.empty();
  const bool figure_render_differs = !figures.empty() && has_topology_layer(prepared.layers);
  std::unique_ptr<FigureCanvas> canvas;
  std::optional<FigureDoc> doc;  // laid out first: its errors come before any long work
  if (!figures.empty() || (scene.output.annotations_in_exr && !exrs.empty()))
    doc = layout_figure(figure_content(prepared), scene.annotations);
  if (!figures.empty()) canvas = std::make_unique<FigureCanvas>(settings.window, doc->paper);
  // The annotations burnt into the EXRs' colour (the previews stay the render).
  std::unique_ptr<AnnotationOverlay> burnt;
  if (scene.output.annotations_in_exr && !exrs.empty())
    burnt = std::make_unique<AnnotationOverlay>(*doc, "annotations", settings.window);
  const std::vector<PreparedLayer> figure_layers = layers_without_topology(prepared.layers);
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
    render_scene(prepared, plain_settings, prepared.inputs(), write, run.progress);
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
}

}  // namespace tl
