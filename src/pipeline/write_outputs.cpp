#include "pipeline/write_outputs.h"

#include <fmt/core.h>

#include <memory>

#include "core/error.h"
#include "core/file_names.h"
#include "output/exr_writer.h"
#include "output/preview_writer.h"
#include "post/post_render.h"

namespace tl {

void check_output_names(const std::vector<std::string>& files, const std::string& where) {
  if (files.empty())
    throw InputError(where, "output.files", "nothing to write",
                     "give -o out.exr (or out.png), or list files in output.files");
  for (const std::string& o : files)
    if (lowercase_extension(o) != ".exr" && !PreviewWriter::handles(o))
      throw InputError("", "-o " + o, "unknown output format",
                       "use .exr (colour and data), .png or .tif (preview)");
}

void write_outputs(const PreparedScene& prepared, const std::vector<std::string>& files,
                   const OutputRun& run) {
  check_output_names(files, prepared.scene.path);
  const SceneDesc& scene = prepared.scene;
  const RenderSettings& settings = prepared.settings;
  std::vector<std::unique_ptr<ExrWriter>> exrs;
  std::vector<std::unique_ptr<PreviewWriter>> previews;
  for (const std::string& o : files) {
    if (lowercase_extension(o) == ".exr") {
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
      h.stress_unit =
          scene.field.unit.empty() ? prepared.stages.field.unit : scene.field.unit;
      exrs.push_back(std::make_unique<ExrWriter>(o, h));
    } else {
      previews.push_back(std::make_unique<PreviewWriter>(o, settings.window, run.software));
    }
  }
  const BandSink write = [&](const FilmBand& band) {
    for (auto& w : exrs) w->write_band(band);
    for (auto& w : previews) w->write_band(band);
  };
  const RenderInputs inputs = prepared.inputs();
  if (!prepared.blur && !prepared.opacity) {
    render(inputs, settings, write, run.progress);  // streaming: bands go straight to the files
  } else {
    const BlurParams* blur = prepared.blur ? &*prepared.blur : nullptr;
    const OpacityParams* opacity = prepared.opacity ? &*prepared.opacity : nullptr;
    const PixelRect needed = post_render_window(settings, blur);
    const double bytes = static_cast<double>(needed.width()) * needed.height() * sizeof(FilmPixel);
    if (bytes > 6e9)
      throw InputError(
          scene.path, "post",
          fmt::format("blur and opacity hold the window in memory ({:.1f} GB here)", bytes / 1e9),
          "render the image in crops (--crop); blurred crops assemble exactly");
    render_with_post(inputs, settings, blur, opacity, write, run.progress);
  }
  for (auto& w : exrs) w->commit();
  for (auto& w : previews) w->commit();
}

}  // namespace tl
