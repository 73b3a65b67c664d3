// exr_writer.h — a tiled OpenEXR file written band by band, so a poster never sits in memory.
//
//   ExrWriter exr("poster.exr", header);     // opens "poster.tmp-<pid>.exr"
//   render(..., [&](const FilmBand& b) { exr.write_band(b); });
//   exr.commit();                            // renamed to poster.exr only now
//
// Channels: R, G, B, A as half; with `data_channels` the channels of film.h at their own type
// (uint for cell.id, float for the rest). The display window is the full image and the data
// window the rendered window, so crops rendered on several machines assemble (oiiotool
// --paste, or any EXR tool that honours data windows) into the full image, bit for bit.
// Bands must arrive in order and be `tile_size` rows high (the last may be lower); tiles go
// out in increasing y, so OpenEXR never buffers them. The header has no time stamp: the same
// pixels give the same file.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "field/scalar.h"
#include "render/film.h"

namespace tl {

struct ExrHeader {
  int width = 0, height = 0;  // the display window
  PixelRect window;           // the data window
  bool data_channels = true;
  std::vector<std::string> extra_channels;  // names of film.h's kExtraChannels it holds
  // Channels named by these scalars (field/scalar.h), computed from each pixel's λ1 and λ2 as
  // it is written (0 where the pixel centre misses the domain); a reader lists them but does
  // not read them back (they follow from lambda1 and lambda2). Never λ1, λ2, τ or τ_R.
  std::vector<Scalar> scalar_channels;
  int tile_size = 64;
  std::string compression = "zip";  // none | zip | zips | piz | rle
  std::string software, scene_hash;
  // "tensorloom:renderIdentity": the whole image's scene (after overrides, without the crop)
  // and the field's digest, "<16 hex>-<16 hex>" — equal for every crop of one render.
  std::string render_identity;
  std::string note;  // "tensorloom:note" when not empty: what a reader must know of the image
  // "tensorloom:provenance" when not empty: how the render was made (pipeline/provenance.h).
  std::string provenance;
  std::array<double, 16> world_to_camera{}, world_to_ndc{};  // row-major, column vectors
  int samples_per_pixel = 1;
  unsigned long long seed = 0;
  // The field's scale (field_scale.h), so a figure can state it: "tensorloom:lambdaRef",
  // "tensorloom:relativeShearConstant" (double attributes, in the field's units).
  double lambda_ref = 1, relative_shear_constant = 1;
  std::string stress_unit;  // "tensorloom:stressUnit" (string), when the scene names one
  // Where the field's plane lies in 3-D (tensor_field.h's PlaneFrame: world = origin + x·e1 +
  // y·e2, x and y the coordinates worldToNDC maps): "tensorloom:planeFrame", a double 3×3
  // whose rows are origin, e1, e2 — for a built-in cut and a solid's cut alike.
  std::array<double, 9> plane_frame{0, 0, 0, 1, 0, 0, 0, 1, 0};
  // Print resolution: the standard "xDensity" (pixels per inch, float) and
  // "tensorloom:sizeMm" (the full image's paper size, v2f in millimetres).
  double dpi = 300;
};

// The kExtraChannels a header names, in kExtraChannels order; throws std::invalid_argument for
// a name that is not one.
std::vector<DataChannel> extra_channels_of(const ExrHeader& h);

class ExrWriter {
 public:
  ExrWriter(const std::string& path, const ExrHeader& header);
  ~ExrWriter();  // removes the temporary file unless committed
  ExrWriter(const ExrWriter&) = delete;
  ExrWriter& operator=(const ExrWriter&) = delete;

  void write_band(const FilmBand& band);
  void commit();  // closes the file and renames it to its final name

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The compression names ExrHeader accepts.
bool is_exr_compression(const std::string& name);

}  // namespace tl
