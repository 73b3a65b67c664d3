// Blur and opacity by a scalar: crops equal the full image bit for bit (the halo), the kernel
// follows the scalar (weight 0 leaves pixels untouched, weight 1 smooths them), and opacity
// scales colour and alpha.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "post/post_render.h"
#include "render/render_fixture.h"

namespace tl {
namespace {

using testing::small_scene;

FilmBand render_post(const RenderSettings& s, const BlurParams* blur, const OpacityParams* op) {
  FilmBand all;
  all.rect = effective_window(s);
  all.pixels.resize(static_cast<std::size_t>(all.rect.width() * all.rect.height()));
  render_with_post(small_scene().inputs(), s, blur, op, [&](const FilmBand& band) {
    for (int y = band.rect.y0; y < band.rect.y1; ++y)
      std::copy_n(&band.at(band.rect.x0, y), band.rect.width(), &all.at(all.rect.x0, y));
  });
  return all;
}

BlurParams blur_low_shear() {
  BlurParams b;
  b.radius_px = 3;
  b.weight.auto_range = false;
  // By τ (absolute): the small scene's relative shear is high almost everywhere.
  b.weight.scalar = Scalar::kTau;
  b.weight.lo = 0, b.weight.hi = 0.5;  // τ ≥ 0.5 sharp, τ = 0 blurred with σ = 3 px
  return b;
}

TEST(ScalarBlur, CropsEqualTheFullImageBitForBit) {
  RenderSettings s = small_scene().settings(2);
  s.band_rows = 16;
  const BlurParams blur = blur_low_shear();
  const FilmBand full = render_post(s, &blur, nullptr);
  for (const PixelRect crop :
       {PixelRect{13, 7, 77, 59}, PixelRect{0, 0, 20, 80}, PixelRect{90, 70, 96, 80}}) {
    s.window = crop;
    const FilmBand part = render_post(s, &blur, nullptr);
    for (int y = crop.y0; y < crop.y1; ++y)
      ASSERT_EQ(std::memcmp(&part.at(crop.x0, y), &full.at(crop.x0, y),
                            sizeof(FilmPixel) * static_cast<std::size_t>(crop.width())),
                0)
          << "row " << y << " of crop " << crop.x0 << "," << crop.y0;
  }
}

TEST(ScalarBlur, KernelFollowsTheScalar) {
  const RenderSettings s = small_scene().settings(2);
  const FilmBand sharp = render_window(small_scene().inputs(), s);
  const BlurParams blur = blur_low_shear();
  const FilmBand blurred = render_post(s, &blur, nullptr);
  double change_low = 0, change_high = 0;
  int low = 0, high = 0;
  for (std::size_t i = 0; i < sharp.pixels.size(); ++i) {
    const FilmPixel& p = sharp.pixels[i];
    if (p.cell_id == kNoCell) {
      EXPECT_EQ(blurred.pixels[i].r, p.r);  // off the domain: untouched
      continue;
    }
    const double w = blur.weight(p);
    const double d = std::abs(blurred.pixels[i].r - p.r) + std::abs(blurred.pixels[i].g - p.g);
    if (w < 0.01) {
      EXPECT_EQ(blurred.pixels[i].r, p.r);  // σ ≈ 0: the pixel keeps its value
      change_high += d, ++high;
    } else if (w > 0.8) {
      change_low += d, ++low;
    }
  }
  ASSERT_GT(low, 100);
  EXPECT_GT(change_low / low, 0.01);  // blurred where τ_R is low
  EXPECT_EQ(change_high, 0.0);
  // Data channels are never blurred.
  for (std::size_t i = 0; i < sharp.pixels.size(); ++i)
    ASSERT_EQ(sharp.pixels[i].tau_r, blurred.pixels[i].tau_r);
}

TEST(ScalarOpacity, ScalesColourAndAlphaByTheWeight) {
  const RenderSettings s = small_scene().settings(1);
  const FilmBand plain = render_window(small_scene().inputs(), s);
  OpacityParams op;
  op.weight = blur_low_shear().weight;
  op.strength = 0.8;
  const FilmBand faded = render_post(s, nullptr, &op);
  for (std::size_t i = 0; i < plain.pixels.size(); ++i) {
    const FilmPixel& p = plain.pixels[i];
    const double k = p.cell_id == kNoCell ? 1.0 : 1 - 0.8 * op.weight(p);
    EXPECT_NEAR(faded.pixels[i].a, p.a * k, 1e-6);
    EXPECT_NEAR(faded.pixels[i].g, p.g * k, 1e-6);
  }
}

}  // namespace
}  // namespace tl
