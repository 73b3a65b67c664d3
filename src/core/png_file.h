// png_file.h — PNG files written with libpng itself. A PNG preview is the commonest output of a
// render, and writing it through the image plugin (image_files.h) loaded OpenImageIO's ~260
// shared libraries: 0.3 s and 100 MB of a 64² preview's 0.66 s (docs/performance.md). libpng is
// loaded with the command anyway (Cairo links it), so a PNG now costs its encoding alone; TIFF
// files, and reading any image, stay with the plugin.
//
//   ImageFileSpec spec{w, h, 4, false, {{"Software", "tensorloom 1.0"}}};
//   std::string error;
//   std::unique_ptr<ImageFileWriter> png = create_png_writer("a.tmp.png", spec, error);
//   png->write_rows(0, h, false, rgba);   // rows in order, as libpng writes them
//   png->close();
//
// The spec's attributes are the plugin's (OpenImageIO's names), each mapped to its chunk, so a
// file reads back alike through either (tests/core/test_png_file.cpp reads it with OpenImageIO):
//
// | attribute | chunk |
// |---|---|
// | `oiio:ColorSpace` = "sRGB" | sRGB (with the gAMA and cHRM it implies) |
// | `XResolution`, `YResolution` (float), `ResolutionUnit` ("in", "cm") | pHYs, pixels per metre |
// | `Software`, `ImageDescription`, any name with a colon (`tensorloom:provenance`) | tEXt, or iTXt
// when the text is not ASCII | | `png:compressionLevel` (int, 0–9) | zlib's level | | `png:filter`
// (int, libpng's PNG_FILTER_* bits) | the rows' filters | | `oiio:UnassociatedAlpha` = 1 | (none:
// PNG's alpha is never premultiplied) |
//
// Any other attribute is an error: a name the writer would drop silently is a bug to find.
#pragma once

#include <memory>
#include <string>

#include "core/image_files.h"

namespace tl {

// Null and `error` set when the file cannot be created or the spec cannot be a PNG.
std::unique_ptr<ImageFileWriter> create_png_writer(const std::string& path,
                                                   const ImageFileSpec& spec, std::string& error);

}  // namespace tl
