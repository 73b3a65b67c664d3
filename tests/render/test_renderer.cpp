// The renderer on a real scene: the same bits for any thread count, tile size, crop window and
// band height; data channels equal the field at pixel centres; packets agree with single rays.
#include <gtest/gtest.h>

#include <tbb/global_control.h>
#include <tbb/task_arena.h>
#include <stdexcept>

#include <cmath>
#include <cstdio>
#include <cstring>

#include "core/binary_io.h"
#include "field/geometry2.h"
#include "field/invariants.h"
#include "render/render_fixture.h"

namespace tl {
namespace {

using testing::small_scene;
using testing::SmallScene;

uint64_t hash_pixels(const FilmBand& film, const PixelRect& region) {
  uint64_t h = fnv1a(nullptr, 0);
  for (int y = region.y0; y < region.y1; ++y)
    h = fnv1a(&film.at(region.x0, y), sizeof(FilmPixel) * static_cast<std::size_t>(region.width()),
              h);
  return h;
}

FilmBand render_with_threads(const RenderSettings& settings, int threads) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
  tbb::task_arena arena(threads);
  FilmBand film;
  arena.execute([&] { film = render_window(small_scene().inputs(), settings); });
  return film;
}

TEST(Renderer, SameBitsForAnyThreadCount) {
  const RenderSettings s = small_scene().settings(4);
  const FilmBand one = render_with_threads(s, 1);
  const PixelRect all{0, 0, s.width, s.height};
  for (int threads : {2, 4})
    EXPECT_EQ(hash_pixels(render_with_threads(s, threads), all), hash_pixels(one, all)) << threads;
}

TEST(Renderer, SameBitsForAnyTileSizeAndBandHeight) {
  RenderSettings s = small_scene().settings(4);
  const PixelRect all{0, 0, s.width, s.height};
  s.tile = 8;
  const uint64_t reference = hash_pixels(render_window(small_scene().inputs(), s), all);
  for (int tile : {16, 64, 5}) {
    s.tile = tile;
    EXPECT_EQ(hash_pixels(render_window(small_scene().inputs(), s), all), reference) << tile;
  }
  s.tile = 16;
  for (int rows : {1, 7, 64}) {
    s.band_rows = rows;
    EXPECT_EQ(hash_pixels(render_window(small_scene().inputs(), s), all), reference) << rows;
  }
}

TEST(Renderer, CropEqualsTheSameRegionOfTheFullFrame) {
  RenderSettings s = small_scene().settings(4);
  const FilmBand full = render_window(small_scene().inputs(), s);
  // Windows that start off the 4 × 4 packet grid, and one of a single pixel.
  for (const PixelRect crop :
       {PixelRect{13, 7, 77, 59}, PixelRect{1, 2, 3, 80}, PixelRect{95, 79, 96, 80}}) {
    s.window = crop;
    const FilmBand part = render_window(small_scene().inputs(), s);
    EXPECT_EQ(part.rect, crop);
    EXPECT_EQ(hash_pixels(part, crop), hash_pixels(full, crop))
        << crop.x0 << "," << crop.y0 << "," << crop.x1 << "," << crop.y1;
  }
}

TEST(Renderer, SeedChangesSamplesButNotData) {
  RenderSettings s = small_scene().settings(4);
  const FilmBand a = render_window(small_scene().inputs(), s);
  s.seed = 8;
  const FilmBand b = render_window(small_scene().inputs(), s);
  int colour_differs = 0;
  for (std::size_t i = 0; i < a.pixels.size(); ++i) {
    colour_differs += a.pixels[i].r != b.pixels[i].r;
    EXPECT_EQ(a.pixels[i].cell_id, b.pixels[i].cell_id);  // from the pixel centre, not a sample
    EXPECT_EQ(a.pixels[i].tau_r, b.pixels[i].tau_r);
  }
  EXPECT_GT(colour_differs, 0);
}

// A colour-only render (previews) skips the data ray: the colour keeps its bits, the data
// channels stay empty — at one sample (the centre) and at several.
TEST(Renderer, ColourOnlyKeepsTheColourAndLeavesTheDataEmpty) {
  for (int spp : {1, 4}) {
    RenderSettings s = small_scene().settings(spp);
    const FilmBand full = render_window(small_scene().inputs(), s);
    s.data_channels = false;
    const FilmBand colour = render_window(small_scene().inputs(), s);
    int had_data = 0;
    for (std::size_t i = 0; i < full.pixels.size(); ++i) {
      const FilmPixel &a = full.pixels[i], &b = colour.pixels[i];
      ASSERT_EQ(b.r, a.r) << spp << " " << i;
      ASSERT_EQ(b.g, a.g) << spp << " " << i;
      ASSERT_EQ(b.b, a.b) << spp << " " << i;
      ASSERT_EQ(b.a, a.a) << spp << " " << i;
      had_data += a.cell_id != kNoCell;
      EXPECT_EQ(b.cell_id, kNoCell);
      EXPECT_EQ(b.tau_r, FilmPixel{}.tau_r);
    }
    EXPECT_GT(had_data, 0);
  }
}

// Colour layers alone skip the cell rates ((s, t) derivatives, η) and the ray differentials in a
// colour-only render, and stripes over a global phase need them only where a sample has no phase:
// the colours are those of the same layers with a debug view of opacity 0 above them, which makes
// the renderer compute the rates everywhere.
TEST(Renderer, LayersThatDoNotReadTheCellRatesSkipThemAndKeepTheirColours) {
  Layer colour;
  colour.kind = ScalarColorLayer{Scalar::kVonMises, ColorMap::kViridis, true, 0, 1};
  const Layer global_stripes = testing::small_scene_desc().layers[1];
  const auto render_with = [](std::vector<Layer> layers, bool everywhere, CellRates expected) {
    SceneDesc d = testing::small_scene_desc();
    if (everywhere) {
      Layer invisible = testing::small_scene_desc().layers[0];  // the fixture's debug view
      invisible.opacity = 0;
      layers.push_back(invisible);
    }
    d.layers = layers;
    StageResults stages;
    stages.field = make_builtin_field(d.field.builtin);
    stages.segmentation = segment_field(stages.field, d.segmentation);
    stages.cells = build_cell_geometry(stages.field, stages.segmentation, d.cells);
    const std::unique_ptr<PreparedScene> p = assemble_scene(d, std::move(stages));
    EXPECT_EQ(cell_rates_read(p->layers, p->phase_minor.has_value(), p->phase_major.has_value()),
              everywhere ? CellRates::kEverywhere : expected);
    // Colour alone skips the ray differentials too (nothing reads the pixel's size).
    EXPECT_EQ(pixel_size_read(p->layers), everywhere || expected != CellRates::kNowhere);
    RenderSettings s = p->settings;
    s.spp = 4, s.seed = 7, s.data_channels = false;
    return render_window(p->inputs(), s);
  };
  for (const auto& [layers, rule] :
       {std::pair{std::vector<Layer>{colour}, CellRates::kNowhere},
        std::pair{std::vector<Layer>{colour, global_stripes}, CellRates::kWhereNoPhase}}) {
    const FilmBand skipped = render_with(layers, false, rule),
                   computed = render_with(layers, true, rule);
    ASSERT_EQ(skipped.pixels.size(), computed.pixels.size());
    int coloured = 0;
    for (std::size_t i = 0; i < skipped.pixels.size(); ++i) {
      const FilmPixel &a = skipped.pixels[i], &b = computed.pixels[i];
      ASSERT_EQ(a.r, b.r) << i;
      ASSERT_EQ(a.g, b.g) << i;
      ASSERT_EQ(a.b, b.b) << i;
      coloured += a.r != skipped.pixels[0].r;
    }
    EXPECT_GT(coloured, 0);  // the picture varies
  }
}

// The world point under pixel centre (x, y) of the fixture's top-down orthographic camera.
Vec2 pixel_centre_on_plane(int x, int y) {
  const RayWithDifferentials r = small_scene().camera->generate(x + 0.5, y + 0.5);
  const double t = -r.ray.origin.z / r.ray.direction.z;
  return {r.ray.origin.x + t * r.ray.direction.x, r.ray.origin.y + t * r.ray.direction.y};
}

TEST(Renderer, DataChannelsEqualTheFieldAtPixelCentres) {
  const SmallScene& sc = small_scene();
  const FilmBand film = render_window(sc.inputs(), sc.settings(4));
  int inside = 0, outside = 0;
  for (int y = 0; y < film.rect.y1; ++y)
    for (int x = 0; x < film.rect.x1; ++x) {
      const FilmPixel& px = film.at(x, y);
      const Vec2 p = pixel_centre_on_plane(x, y);
      const auto tensor = interpolate(sc.field, *sc.locator, p);
      if (!tensor) {  // off the domain: the "none" values and the background colour
        ++outside;
        EXPECT_EQ(px.cell_id, kNoCell);
        EXPECT_TRUE(std::isinf(px.z));
        const double margin = 1 + 1.5 * SmallScene::kViewWidth / SmallScene::kWidth;
        if (std::max(std::abs(p.x), std::abs(p.y)) > margin) {
          EXPECT_NEAR(px.b, 0.3, 1e-6);
        }
        continue;
      }
      if (px.cell_id == kNoCell) continue;  // (a centre within float rounding of the border)
      ++inside;
      const Eigen2 e = eigen_decompose(*tensor);
      const Invariants inv =
          compute_invariants(e, sc.prepared->field_scale.relative_shear_constant);
      const double scale = std::max(1.0, std::abs(e.lambda1) + std::abs(e.lambda2));
      EXPECT_NEAR(px.lambda1, e.lambda1, 2e-5 * scale) << x << "," << y;
      EXPECT_NEAR(px.lambda2, e.lambda2, 2e-5 * scale) << x << "," << y;
      EXPECT_NEAR(px.tau_r, inv.tau_r, 2e-5) << x << "," << y;
      EXPECT_NEAR(px.tau, inv.tau, 2e-5 * scale) << x << "," << y;
      EXPECT_NEAR(px.z, 5.0, 1e-5);
      EXPECT_GE(px.s, -1e-4);
      EXPECT_LE(px.s, 1 + 1e-4);
    }
  EXPECT_GT(inside, 5000);
  EXPECT_GT(outside, 100);  // the image is wider than the domain
}

TEST(Renderer, CellIdIsTheCellHoldingThePixelCentre) {
  const SmallScene& sc = small_scene();
  const FilmBand film = render_window(sc.inputs(), sc.settings(1));
  std::vector<const CellMesh*> by_id(sc.segmentation.cells.size(), nullptr);
  for (const CellMesh& c : sc.cells.cells) by_id[c.cell] = &c;
  int checked = 0, wrong = 0;
  for (int y = 0; y < film.rect.y1; y += 3)
    for (int x = 0; x < film.rect.x1; x += 3) {
      const uint32_t id = film.at(x, y).cell_id;
      if (id == kNoCell) continue;
      ++checked;
      const CellMesh& c = *by_id.at(id);
      const Vec2 p = pixel_centre_on_plane(x, y);
      bool in = false;
      for (const auto& t : c.triangles) {
        const Vec2 a = c.points[t[0]], b = c.points[t[1]], d = c.points[t[2]];
        const double e = 1e-9;
        if (cross(b - a, p - a) >= -e && cross(d - b, p - b) >= -e && cross(a - d, p - d) >= -e)
          in = true;
      }
      wrong += !in;
    }
  EXPECT_GT(checked, 500);
  EXPECT_EQ(wrong, 0);
}

TEST(Renderer, PacketsAgreeWithSingleRays) {
  RenderSettings s = small_scene().settings(4);
  const FilmBand packets = render_window(small_scene().inputs(), s);
  s.tracer = Tracer::kSingle;
  const FilmBand single = render_window(small_scene().inputs(), s);
  int differ = 0;
  for (std::size_t i = 0; i < packets.pixels.size(); ++i)
    differ += std::memcmp(&packets.pixels[i], &single.pixels[i], sizeof(FilmPixel)) != 0;
  // Both paths run Embree's same watertight triangle test on the same float rays, so even a
  // ray through a shared edge reports the same triangle: no pixel may differ.
  EXPECT_EQ(differ, 0);
}

// A sink that fails (a full disk) stops the render with its exception, after the bands before
// it, and leaves nothing behind: under the asan preset LeakSanitizer checks that the bands in
// flight are freed (they once leaked with the pipeline's tokens).
TEST(Renderer, AFailingSinkStopsTheRenderCleanly) {
  RenderSettings s = small_scene().settings(1);
  s.band_rows = 8;
  int bands = 0;
  EXPECT_THROW(render(small_scene().inputs(), s,
                      [&](const FilmBand&) {
                        if (++bands == 3) throw std::runtime_error("disk full");
                      }),
               std::runtime_error);
  EXPECT_EQ(bands, 3);
}

TEST(Renderer, ImpossibleSettingsAreRefused) {
  RenderSettings s = small_scene().settings(1);
  s.window = {0, 0, s.width + 1, s.height};
  EXPECT_THROW(render_window(small_scene().inputs(), s), std::invalid_argument);
  s = small_scene().settings(1);
  s.spp = 0;
  EXPECT_THROW(render_window(small_scene().inputs(), s), std::invalid_argument);
}

}  // namespace
}  // namespace tl

namespace tl {
namespace {

// The field scale (field_scale.h) makes every encoding scale-free: the same stresses in other
// units (×1000, as kPa to MPa) give the same picture — Eq. 5's stripe spacing, τ_R and λ colours
// with automatic ranges, glyph shapes and sizes. Without λ_ref, tanh would saturate at ×1000.
TEST(FieldScale, EncodingsDoNotDependOnTheFieldsUnits) {
  SceneDesc d = testing::small_scene_desc();
  Layer colour;
  colour.kind = ScalarColorLayer{Scalar::kTauR, ColorMap::kBlueRed, true, 0, 1};
  StripeLayer stripes;
  stripes.scale.period_px = 6;
  stripes.scale.frequency = FrequencyMode::kEigenvalue;
  stripes.color.by_scalar = ScalarColorLayer{Scalar::kLambda2, ColorMap::kCoolWarm, true, 0, 1};
  stripes.background = {0, 0, 0, 0};
  Layer striped;
  striped.kind = stripes;
  d.layers = {colour, striped};
  d.glyphs = GlyphsDesc{};
  const auto render_scaled = [&](double factor) {
    StageResults stages;
    stages.field = testing::small_scene().field;
    stages.segmentation = testing::small_scene().segmentation;
    stages.cells = testing::small_scene().cells;
    const auto scale = [&](SymTensor2& t) { t.xx *= factor, t.xy *= factor, t.yy *= factor; };
    for (SymTensor2& t : stages.field.tensors) scale(t);
    for (CellMesh& c : stages.cells.cells) {
      for (SymTensor2& t : c.tensors) scale(t);
      scale(c.barycentroid_tensor);
    }
    const std::unique_ptr<PreparedScene> p = assemble_scene(d, std::move(stages));
    EXPECT_GT(p->glyphs.size(), 10u);
    return std::make_pair(render_window(p->inputs(), p->settings), p->field_scale.lambda_ref);
  };
  const auto [plain, ref_plain] = render_scaled(1);
  const auto [scaled, ref_scaled] = render_scaled(1000);
  EXPECT_NEAR(ref_scaled, 1000 * ref_plain, 1e-9 * ref_scaled);
  ASSERT_EQ(plain.pixels.size(), scaled.pixels.size());
  std::size_t differ = 0;
  for (std::size_t i = 0; i < plain.pixels.size(); ++i) {
    const FilmPixel &a = plain.pixels[i], &b = scaled.pixels[i];
    differ +=
        std::abs(a.r - b.r) > 2e-3f || std::abs(a.g - b.g) > 2e-3f || std::abs(a.b - b.b) > 2e-3f;
  }
  std::printf("units x1000: %zu of %zu pixels differ by more than 2e-3\n", differ,
              plain.pixels.size());
  EXPECT_LE(differ, plain.pixels.size() / 1000) << differ << " pixels differ";
}

}  // namespace
}  // namespace tl
