// scalar_blur.h — blur and opacity steered by a scalar (§5.2.2 "Blur by Derived Scalar
// Quantities"), applied to the rendered colour after rendering.
//
//   parameter  JSON key (scene "post.blur" / "post.opacity")  default  meaning
//   scalar     "scalar"     "tauR"   any scalar (field/scalar.h), read from the
//                                    pixel's data channels
//   range      "range"      "auto"   [lo, hi] mapped to a weight in [0, 1]; auto: the field's
//                                    area-weighted 1st to 99th percentile
//   invert     "invert"     true     true: low values get the most (isotropic regions blurred,
//                                    anisotropic ones kept sharp, as the paper)
//   radius_px  "radius_px"  6        blur: the Gaussian σ at weight 1, pixels (σ = weight·radius)
//   strength   "strength"   1        opacity: colour and alpha scaled by 1 − strength·weight
//
// The blur is a gather: each pixel averages its neighbours with a Gaussian of its own σ, first
// along the row, then along the column (separable, so the cost is O(σ) per pixel), with taps
// outside the image left out and the weights renormalized. A pixel depends only on pixels
// within halo_px() of it, so a crop rendered with that halo and blurred gives the same bits as
// the same region of the full image. Pixels whose centre misses the domain are not blurred.
#pragma once

#include "render/film.h"
#include "shading/scalar_color_layer.h"

namespace tl {

struct ScalarWeight {
  Scalar scalar = Scalar::kTauR;
  bool auto_range = true;
  double lo = 0, hi = 1;
  bool invert = true;

  double operator()(const FilmPixel& p) const;  // in [0, 1]; 0 where the centre missed
};

struct BlurParams {
  ScalarWeight weight;
  double radius_px = 6;
};

struct OpacityParams {
  ScalarWeight weight;
  double strength = 1;
};

// Pixels a blurred pixel depends on, in each direction.
int halo_px(const BlurParams& params);

// Blurs the colour of `film` in place (data channels untouched). `image_width`/`height` are the
// full image's, so that taps beyond the image border are left out the same way in any crop.
void blur_by_scalar(FilmBand& film, const BlurParams& params, int image_width, int image_height);

void opacity_by_scalar(FilmBand& film, const OpacityParams& params);

}  // namespace tl
