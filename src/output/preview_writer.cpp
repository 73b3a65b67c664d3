#include "output/preview_writer.h"

#include <cmath>
#include <filesystem>
#include <vector>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/file_names.h"
#include "core/image_files.h"
#include "core/output_kinds.h"
#include "output/quantize8.h"
#include "shading/color.h"

namespace tl {

struct PreviewWriter::Impl {
  std::string path, temporary;
  PixelRect window;
  bool sixteen_bit = false;
  std::unique_ptr<ImageFileWriter> out;
  bool committed = false;
};

bool PreviewWriter::handles(const std::string& path) {
  const std::optional<OutputKind> kind = output_kind(path);
  return kind && output_format(*kind).preview;
}

PreviewWriter::PreviewWriter(const std::string& path, const PixelRect& window,
                             const std::string& software, double dpi,
                             const std::string& render_identity, const std::string& provenance)
    : impl_(new Impl) {
  Impl& s = *impl_;
  s.path = path;
  s.temporary = temporary_name_keeping_extension(path);
  s.window = window;
  s.sixteen_bit = output_kind(path) != OutputKind::kPng;
  ImageFileSpec spec{window.width(), window.height(), 4, s.sixteen_bit, {}};
  const auto set = [&](std::string name, std::variant<std::string, float, int> v) {
    spec.attributes.push_back({std::move(name), std::move(v)});
  };
  set("oiio:UnassociatedAlpha", 1);
  set("oiio:ColorSpace", "sRGB");
  set("Software", software);
  set("XResolution", static_cast<float>(dpi));
  set("YResolution", static_cast<float>(dpi));
  set("ResolutionUnit", "in");
  if (!render_identity.empty()) set("tensorloom:renderIdentity", render_identity);
  if (!provenance.empty()) set("tensorloom:provenance", provenance);  // PNG: tEXt
  if (s.sixteen_bit && !render_identity.empty())  // TIFF keeps only its own tags
    set("ImageDescription", "tensorloom:renderIdentity=" + render_identity +
                                (provenance.empty() ? "" : "\ntensorloom:provenance=") +
                                provenance);
  if (s.sixteen_bit) set("compression", "zip");
  // zlib level 3, not libpng's 6: Fig. 4c at 2048² renders to PNG 10 % faster (the encoder
  // runs in the band sink, beside the renderer) for a file 6 % larger (docs/performance.md).
  set("png:compressionLevel", 3);
  // No row filter (PNG_FILTER_NONE), not libpng's choice among all five per row: the filters'
  // trials were 7 % of a poster's process, and on these pictures (flat colour, stripes, the
  // samples' noise at edges) no filter also gives the smaller file (Fig. 4c at 2048²: 2.80
  // against 3.34 MB; Fig. 5a 1.20 against 1.20; a poster band 25.1 against 25.5).
  constexpr int kPngFilterNone = 0x08;
  set("png:filter", kPngFilterNone);
  std::string error;
  s.out = create_image_writer(s.temporary, s.temporary, spec, error);
  if (!s.out)
    throw InputError(path, "", "cannot create the preview: " + error,
                     "check that the folder exists and is writable");
}

PreviewWriter::~PreviewWriter() {
  if (impl_ && !impl_->committed) {
    impl_->out.reset();  // closes the file before it is removed
    std::error_code ec;
    std::filesystem::remove(impl_->temporary, ec);
  }
}

void PreviewWriter::write_band(const FilmBand& band) {
  Impl& s = *impl_;
  const double levels = s.sixteen_bit ? 65535.0 : 255.0;
  std::vector<uint16_t> wide;
  std::vector<uint8_t> narrow;
  const std::size_t n = band.pixels.size() * 4;
  (s.sixteen_bit ? wide.resize(n) : narrow.resize(n));
  const Quantizer8 &srgb8 = srgb8_table(), &linear8 = linear8_table();
  for (std::size_t i = 0; i < band.pixels.size(); ++i) {
    const FilmPixel& p = band.pixels[i];
    const double a = clamp01(p.a);
    const double inv = a > 0 ? 1.0 / a : 0.0;
    if (!s.sixteen_bit) {  // the same bytes as below, by table (quantize8.h)
      uint8_t* out = &narrow[4 * i];
      out[0] = srgb8(p.r * inv), out[1] = srgb8(p.g * inv), out[2] = srgb8(p.b * inv);
      out[3] = linear8(a);
      continue;
    }
    const double v[4] = {linear_to_srgb(p.r * inv), linear_to_srgb(p.g * inv),
                         linear_to_srgb(p.b * inv), a};
    for (int c = 0; c < 4; ++c)
      wide[4 * i + static_cast<std::size_t>(c)] = static_cast<uint16_t>(std::round(v[c] * levels));
  }
  const int y0 = band.rect.y0 - s.window.y0, y1 = band.rect.y1 - s.window.y0;
  const std::string error = s.sixteen_bit ? s.out->write_rows(y0, y1, true, wide.data())
                                          : s.out->write_rows(y0, y1, false, narrow.data());
  if (!error.empty())
    throw InputError(s.path, "", "cannot write the preview: " + error, "check the free disk space");
}

void PreviewWriter::write_encoded(int y0, int y1, const void* rgba) {
  Impl& s = *impl_;
  const std::string error =
      s.out->write_rows(y0 - s.window.y0, y1 - s.window.y0, s.sixteen_bit, rgba);
  if (!error.empty())
    throw InputError(s.path, "", "cannot write the preview: " + error, "check the free disk space");
}

void PreviewWriter::commit() {
  Impl& s = *impl_;
  if (const std::string error = s.out->close(); !error.empty())
    throw InputError(s.path, "", "cannot finish the preview: " + error,
                     "check the free disk space");
  s.out.reset();
  commit_temporary(s.temporary, s.path);
  s.committed = true;
}

}  // namespace tl
