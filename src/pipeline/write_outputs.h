// write_outputs.h — render a prepared scene to files: tiled EXR (colour and data channels) and
// PNG/TIFF previews, streamed band by band, or through post-processing (blur, opacity) when the
// scene asks for it. Every file appears under its name only when complete.
//
//   write_outputs(*prepared, {"out.exr", "out.png"}, OutputRun{"tensorloom 0.1.0"});
#pragma once

#include <string>
#include <vector>

#include "pipeline/prepared_scene.h"

namespace tl {

struct OutputRun {
  std::string software;   // written into the files' metadata
  TileProgress progress;  // may be empty
};

// Throws InputError for an unknown extension (before any work) or a post-processed window too
// large to hold in memory.
void write_outputs(const PreparedScene& prepared, const std::vector<std::string>& files,
                   const OutputRun& run);

// Throws InputError naming `where` unless every file has an extension we write.
void check_output_names(const std::vector<std::string>& files, const std::string& where);

}  // namespace tl
