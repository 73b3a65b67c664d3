// exr_preview.h — the PNG/TIFF preview of an EXR tensorloom wrote, as the render would have
// written it beside the EXR (the same encoding: preview_writer.h), read band by band so a
// poster's EXR never sits in memory. A regression suite's report shows references this way.
//
//   write_preview_of_exr("references/fig4a.exr", "report/fig4a/reference.png", "tensorloom");
#pragma once

#include <string>

namespace tl {

// Throws InputError naming `exr` when it is not one of ours (exr_reader.h), or `preview` when
// it cannot be written; the preview appears under its name only when whole.
void write_preview_of_exr(const std::string& exr, const std::string& preview,
                          const std::string& software);

}  // namespace tl
