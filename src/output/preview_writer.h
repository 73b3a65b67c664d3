// preview_writer.h — an 8-bit PNG or 16-bit TIFF of the colour, sRGB-encoded, written band by
// band (scanlines in order), so previews of posters stay in bounded memory.
//
// The film's premultiplied linear RGBA is un-premultiplied, then encoded with the sRGB
// transfer function; alpha stays linear (PNG and TIFF store unassociated alpha). A crop
// writes just the window. The resolution tags carry the print dpi (PNG pHYs in pixels per
// metre, TIFF XResolution/YResolution per inch). Like every output, it goes to a temporary
// name first.
#pragma once

#include <memory>
#include <string>

#include "render/film.h"

namespace tl {

class PreviewWriter {
 public:
  // Chooses PNG (8 bit) or TIFF (16 bit) by the extension of `path`. `render_identity` (the
  // EXR's, exr_writer.h) goes into the file as the text "tensorloom:renderIdentity" (a PNG
  // tEXt chunk, TIFF's ImageDescription), so a farm's preview crops can be checked; and
  // `provenance` (pipeline/provenance.h) as "tensorloom:provenance" (PNG: a tEXt chunk; TIFF:
  // the description's second line).
  PreviewWriter(const std::string& path, const PixelRect& window, const std::string& software,
                double dpi = 300, const std::string& render_identity = "",
                const std::string& provenance = "");
  ~PreviewWriter();
  PreviewWriter(const PreviewWriter&) = delete;
  PreviewWriter& operator=(const PreviewWriter&) = delete;

  void write_band(const FilmBand& band);
  // Rows [y0, y1) of the window, already encoded: RGBA in the file's own type (8 bits for PNG,
  // 16 for TIFF), as read back from a preview of the same kind (the farm's assembly).
  void write_encoded(int y0, int y1, const void* rgba);
  void commit();

  static bool handles(const std::string& path);  // .png, .tif, .tiff

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tl
