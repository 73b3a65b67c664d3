// write_outputs.h — render a prepared scene to files: tiled EXR (colour and data channels) and
// PNG/TIFF previews, streamed band by band, or through post-processing (blur, opacity) when the
// scene asks for it. Every file appears under its name only when complete.
//
//   write_outputs(*prepared, {"out.exr", "out.png"}, OutputRun{"tensorloom 0.1.0"});
#pragma once

#include <string>
#include <vector>

#include "pipeline/prepared_scene.h"
#include "pipeline/provenance.h"

namespace tl {

struct OutputRun {
  std::string software;   // written into the files' metadata
  TileProgress progress;  // may be empty
  // A PNG or TIFF figure page is drawn whole in memory (4 bytes a pixel): larger pages are
  // refused before the render (the command line's --max-page-pixels). An A0 page at 600 dpi
  // is 5.6e8.
  double max_page_pixels = 6e8;
  BuildInfo build = {};  // into each file's provenance (provenance.h); unknown unless given
  // The render already made (render_to_memory): the EXRs, previews and figure pages that show
  // the render as it is are written from it, not rendered again (a figure whose topology layers
  // become vector paths still renders its own picture).
  const FilmBand* rendered = nullptr;
};

// The whole render window in memory, through post-processing, data channels included: what
// write_outputs would stream to its files (the Python module's images). Throws InputError when
// the window would take more than `max_bytes`.
FilmBand render_to_memory(const PreparedScene& prepared, const TileProgress& progress = {},
                          double max_bytes = 8e9);

// Throws InputError for an unknown extension (before any work), a raster figure page over
// run.max_page_pixels or a post-processed window too large to hold in memory (both before the
// render).
void write_outputs(const PreparedScene& prepared, const std::vector<std::string>& files,
                   const OutputRun& run);

// The note every EXR of this render carries ("tensorloom:note"), "" when none: a field
// isotropic everywhere (PreparedScene::isotropic_everywhere) draws directions it does not have.
std::string isotropy_note(const PreparedScene& prepared);

// Throws InputError naming `where` unless every file has an extension we write, no two name
// the same file, and each one's folder exists and is writable (and the name is not a folder):
// checked before any long work, so a run does not fail after its render.
void check_output_names(const std::vector<std::string>& files, const std::string& where);
// The second half alone, for any command's outputs (segment's reports, field's .vtu): no two
// name the same file, each one's folder exists and is writable, and the name is no folder.
void check_output_places(const std::vector<std::string>& files);

}  // namespace tl
