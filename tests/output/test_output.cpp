// Outputs read back with OpenImageIO: EXR channel names, types and values (equal to the field
// at pixel centres), crops with the full display window, metadata, identical bytes for
// identical pixels, no file under the final name unless complete; PNG previews in sRGB.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include <OpenImageIO/imageio.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>

#include <Imath/half.h>
#include "core/atomic_file.h"
#include "core/error.h"
#include "field/invariants.h"
#include "field/local_origin.h"
#include "output/exr_compare.h"
#include "output/exr_reader.h"
#include "output/exr_writer.h"
#include "output/preview_writer.h"
#include "render/render_fixture.h"
#include "shading/color.h"

namespace tl {
namespace {

// The sRGB transfer (IEC 61966-2-1) written out here, not the code's linear_to_srgb; the table
// below pins it to published values.
double srgb_reference(double linear) {
  const double c = std::clamp(linear, 0.0, 1.0);
  return c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1 / 2.4) - 0.055;
}

TEST(Srgb, PublishedValues) {
  // Linear 0.18 (18 % grey) is sRGB 0.4614; 0.5 is 0.7354; the knee 0.0031308 maps to 0.04045.
  EXPECT_NEAR(srgb_reference(0.18), 0.4614, 1e-4);
  EXPECT_NEAR(srgb_reference(0.5), 0.7354, 1e-4);
  EXPECT_NEAR(srgb_reference(0.0031308), 0.04045, 1e-5);
  for (double v : {0.0, 0.001, 0.0031308, 0.05, 0.18, 0.5, 0.9, 1.0})
    EXPECT_NEAR(linear_to_srgb(v), srgb_reference(v), 1e-15) << v;
}

namespace fs = std::filesystem;
using testing::small_scene;
using testing::SmallScene;

std::string temp_path(const std::string& name) {
  return (fs::temp_directory_path() / ("tl_output_test_" + name)).string();
}

ExrHeader header_for(const RenderSettings& s) {
  ExrHeader h;
  h.width = s.width, h.height = s.height, h.window = effective_window(s);
  h.tile_size = s.band_rows;
  h.software = "tensorloom test";
  h.scene_hash = "0123456789abcdef";
  h.render_identity = "0123456789abcdef-fedcba9876543210";
  h.world_to_camera = small_scene().camera->world_to_camera();
  // A translation no float holds (a mesh placed at 10^9 + 0.1).
  h.world_to_ndc = from_field_coordinates(small_scene().camera->world_to_ndc(), {1e9 + 0.1, 0});
  h.samples_per_pixel = s.spp;
  h.lambda_ref = 0.246;
  h.relative_shear_constant = 0.0123;
  h.stress_unit = "MPa";
  h.plane_frame = {0.1, -0.2, 0.3, 0.6, 0.8, 0, 0, 0, 1};
  return h;
}

// Renders the fixture straight into an EXR file, band by band, and returns the pixels too.
FilmBand render_exr(const std::string& path, const RenderSettings& s) {
  FilmBand all;
  all.rect = effective_window(s);
  all.pixels.resize(static_cast<std::size_t>(all.rect.width() * all.rect.height()));
  ExrWriter exr(path, header_for(s));
  render(small_scene().inputs(), s, [&](const FilmBand& band) {
    exr.write_band(band);
    for (int y = band.rect.y0; y < band.rect.y1; ++y)
      std::copy_n(&band.at(band.rect.x0, y), band.rect.width(), &all.at(all.rect.x0, y));
  });
  exr.commit();
  return all;
}

int channel(const OIIO::ImageSpec& spec, const char* name) {
  for (int c = 0; c < spec.nchannels; ++c)
    if (spec.channelnames[static_cast<std::size_t>(c)] == name) return c;
  return -1;
}

TEST(ExrOutput, ChannelsTypesAndValuesReadBack) {
  RenderSettings s = small_scene().settings(4);
  s.band_rows = 32;
  const std::string path = temp_path("full.exr");
  const FilmBand film = render_exr(path, s);
  auto in = OIIO::ImageInput::open(path);
  ASSERT_TRUE(in) << OIIO::geterror();
  const OIIO::ImageSpec& spec = in->spec();
  EXPECT_EQ(spec.width, s.width);
  EXPECT_EQ(spec.height, s.height);
  EXPECT_EQ(spec.tile_width, 32);
  const std::vector<std::pair<const char*, OIIO::TypeDesc>> expected = {
      {"R", OIIO::TypeDesc::HALF},
      {"G", OIIO::TypeDesc::HALF},
      {"B", OIIO::TypeDesc::HALF},
      {"A", OIIO::TypeDesc::HALF},
      {"cell.id", OIIO::TypeDesc::UINT},
      {"glyph.id", OIIO::TypeDesc::UINT},
      {"tauR", OIIO::TypeDesc::FLOAT},
      {"tau", OIIO::TypeDesc::FLOAT},
      {"lambda1", OIIO::TypeDesc::FLOAT},
      {"lambda2", OIIO::TypeDesc::FLOAT},
      {"s", OIIO::TypeDesc::FLOAT},
      {"t", OIIO::TypeDesc::FLOAT},
      {"etaS", OIIO::TypeDesc::FLOAT},
      {"etaT", OIIO::TypeDesc::FLOAT},
      {"phase.major", OIIO::TypeDesc::FLOAT},
      {"phase.minor", OIIO::TypeDesc::FLOAT},
      {"Z", OIIO::TypeDesc::FLOAT}};
  EXPECT_EQ(spec.nchannels, static_cast<int>(expected.size()));
  for (const auto& [name, type] : expected) {
    const int c = channel(spec, name);
    ASSERT_GE(c, 0) << name;
    EXPECT_EQ(spec.channelformat(c), type) << name;
  }
  EXPECT_EQ(spec.get_string_attribute("software"), "tensorloom test");
  EXPECT_EQ(spec.get_string_attribute("tensorloom:sceneHash"), "0123456789abcdef");
  EXPECT_EQ(spec.get_int_attribute("samplesPerPixel"), 4);
  // The field's scale, so a figure can state it.
  double lambda_ref = 0, shear_constant = 0;
  ASSERT_TRUE(spec.getattribute("tensorloom:lambdaRef", OIIO::TypeDesc::DOUBLE, &lambda_ref));
  ASSERT_TRUE(spec.getattribute("tensorloom:relativeShearConstant", OIIO::TypeDesc::DOUBLE,
                                &shear_constant));
  EXPECT_EQ(lambda_ref, 0.246);
  EXPECT_EQ(shear_constant, 0.0123);
  EXPECT_EQ(spec.get_string_attribute("tensorloom:stressUnit"), "MPa");
  EXPECT_NE(spec.find_attribute("worldToCamera"), nullptr);

  // Read as float (ids read exactly as uint separately) and compare with the film and field.
  const int r = channel(spec, "R"), a = channel(spec, "A"), tr = channel(spec, "tauR"),
            l1 = channel(spec, "lambda1"), l2 = channel(spec, "lambda2"),
            id = channel(spec, "cell.id");
  std::vector<float> px(static_cast<std::size_t>(s.width * s.height * spec.nchannels));
  ASSERT_TRUE(in->read_image(0, 0, 0, spec.nchannels, OIIO::TypeDesc::FLOAT, px.data()));
  std::vector<uint32_t> ids(static_cast<std::size_t>(s.width * s.height));
  ASSERT_TRUE(in->read_image(0, 0, id, id + 1, OIIO::TypeDesc::UINT, ids.data()));
  int compared = 0;
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      const std::size_t i = static_cast<std::size_t>(y * s.width + x);
      const float* p = &px[i * static_cast<std::size_t>(spec.nchannels)];
      const FilmPixel& f = film.at(x, y);
      EXPECT_NEAR(p[r], f.r, 1e-3 * std::max(1.0f, f.r));  // half precision
      EXPECT_NEAR(p[a], f.a, 1e-3);
      EXPECT_EQ(ids[i], f.cell_id);
      if (f.cell_id == kNoCell) continue;
      const RayWithDifferentials ray = small_scene().camera->generate(x + 0.5, y + 0.5);
      const double t = -ray.ray.origin.z / ray.ray.direction.z;
      const Vec2 q{ray.ray.origin.x + t * ray.ray.direction.x,
                   ray.ray.origin.y + t * ray.ray.direction.y};
      const auto tensor = interpolate(small_scene().field, *small_scene().locator, q);
      if (!tensor) continue;
      const Eigen2 e = eigen_decompose(*tensor);
      const double scale = std::max(1.0, std::abs(e.lambda1) + std::abs(e.lambda2));
      const double A = small_scene().prepared->field_scale.relative_shear_constant;
      EXPECT_NEAR(p[tr], compute_invariants(e, A).tau_r, 2e-5);
      EXPECT_NEAR(p[l1], e.lambda1, 2e-5 * scale);
      EXPECT_NEAR(p[l2], e.lambda2, 2e-5 * scale);
      ++compared;
    }
  EXPECT_GT(compared, 5000);
  fs::remove(path);
}

TEST(ExrOutput, CropKeepsTheFullDisplayWindowAndAssembles) {
  RenderSettings s = small_scene().settings(1);
  const std::string full_path = temp_path("whole.exr"), crop_path = temp_path("crop.exr");
  render_exr(full_path, s);
  s.window = {10, 20, 70, 50};
  render_exr(crop_path, s);
  auto crop = OIIO::ImageInput::open(crop_path);
  auto full = OIIO::ImageInput::open(full_path);
  ASSERT_TRUE(crop && full);
  const OIIO::ImageSpec& c = crop->spec();
  EXPECT_EQ(c.x, 10);
  EXPECT_EQ(c.y, 20);
  EXPECT_EQ(c.width, 60);
  EXPECT_EQ(c.height, 30);
  EXPECT_EQ(c.full_x, 0);
  EXPECT_EQ(c.full_width, SmallScene::kWidth);
  EXPECT_EQ(c.full_height, SmallScene::kHeight);
  const int n = c.nchannels;
  std::vector<float> a(static_cast<std::size_t>(60 * 30 * n)), b(a.size());
  ASSERT_TRUE(crop->read_image(0, 0, 0, n, OIIO::TypeDesc::FLOAT, a.data()));
  std::vector<float> whole(static_cast<std::size_t>(SmallScene::kWidth * SmallScene::kHeight * n));
  ASSERT_TRUE(full->read_image(0, 0, 0, n, OIIO::TypeDesc::FLOAT, whole.data()));
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < 60; ++x)
      for (int k = 0; k < n; ++k) {
        const float u = a[static_cast<std::size_t>((y * 60 + x) * n + k)];
        const float v =
            whole[static_cast<std::size_t>(((y + 20) * SmallScene::kWidth + x + 10) * n + k)];
        ASSERT_TRUE(u == v || (std::isinf(u) && std::isinf(v))) << x << "," << y << " ch " << k;
      }
  fs::remove(full_path);
  fs::remove(crop_path);
}

std::string file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

// What the farm's assembly relies on: ExrReader gives back ExrWriter's header and pixels
// (colour to half precision, data channels exactly), and writing them again through the
// writer makes the same file.
TEST(ExrReader, ReadsBackTheWritersHeaderAndPixels) {
  RenderSettings s = small_scene().settings(2);
  s.band_rows = 16;
  s.window = {0, 16, SmallScene::kWidth, 64};  // a crop of whole bands
  const std::string path = temp_path("reread.exr"), again = temp_path("rewritten.exr");
  const FilmBand film = render_exr(path, s);
  ExrReader reader(path);
  const ExrHeader& h = reader.header();
  const ExrHeader w = header_for(s);
  EXPECT_EQ(h.width, w.width);
  EXPECT_EQ(h.height, w.height);
  EXPECT_EQ(h.window, w.window);
  EXPECT_EQ(h.tile_size, 16);
  EXPECT_EQ(h.scene_hash, w.scene_hash);
  EXPECT_EQ(h.stress_unit, "MPa");
  EXPECT_EQ(h.lambda_ref, 0.246);
  EXPECT_EQ(h.samples_per_pixel, 2);
  EXPECT_EQ(h.dpi, 300);
  // The matrices exactly: tensorloom's double copies beside the standard float ones (a mesh at
  // 10^9 needs them).
  EXPECT_EQ(h.world_to_camera, w.world_to_camera);
  EXPECT_EQ(h.world_to_ndc, w.world_to_ndc);
  EXPECT_EQ(h.render_identity, w.render_identity);
  EXPECT_EQ(h.plane_frame, w.plane_frame);  // doubles, exactly
  ExrWriter writer(again, h);
  for (int y = 16; y < 64; y += 16) {
    FilmBand band;
    band.rect = {0, y, SmallScene::kWidth, y + 16};
    reader.read_band(band);
    for (int yy = band.rect.y0; yy < band.rect.y1; ++yy)
      for (int x = 0; x < SmallScene::kWidth; ++x) {
        const FilmPixel &a = band.at(x, yy), &b = film.at(x, yy);
        ASSERT_EQ(a.r, static_cast<float>(Imath::half(b.r))) << x << "," << yy;
        ASSERT_EQ(a.cell_id, b.cell_id);
        ASSERT_EQ(a.tau_r, b.tau_r);
        ASSERT_TRUE(a.z == b.z);
      }
    writer.write_band(band);
  }
  writer.commit();
  EXPECT_EQ(file_bytes(path), file_bytes(again));
  FilmBand outside;
  outside.rect = {0, 0, SmallScene::kWidth, 16};  // above the crop
  EXPECT_THROW(reader.read_band(outside), std::logic_error);
  EXPECT_THROW(ExrReader(temp_path("missing.exr")), InputError);
  fs::remove(path);
  fs::remove(again);
}

TEST(ExrOutput, SamePixelsGiveTheSameFile) {
  const RenderSettings s = small_scene().settings(1);
  const std::string a = temp_path("a.exr"), b = temp_path("b.exr");
  render_exr(a, s);
  render_exr(b, s);
  EXPECT_EQ(file_bytes(a), file_bytes(b));
  fs::remove(a);
  fs::remove(b);
}

TEST(ExrOutput, NothingUnderTheFinalNameUnlessCommitted) {
  const RenderSettings s = small_scene().settings(1);
  const std::string path = temp_path("abandoned.exr");
  fs::remove(path);
  {
    ExrWriter exr(path, header_for(s));
    EXPECT_TRUE(fs::exists(temporary_name_keeping_extension(path)));
    EXPECT_FALSE(fs::exists(path));
  }  // destroyed without commit, as when rendering throws
  EXPECT_FALSE(fs::exists(path));
  EXPECT_FALSE(fs::exists(temporary_name_keeping_extension(path)));
  ExrHeader h = header_for(s);
  EXPECT_THROW(ExrWriter("/nonexistent-folder/x.exr", h), InputError);
}

TEST(PreviewOutput, PngIsUnpremultipliedSrgb) {
  RenderSettings s = small_scene().settings(1);
  s.background = {0, 0, 0, 0};
  const std::string path = temp_path("preview.png");
  FilmBand film;
  {
    PreviewWriter png(path, {0, 0, s.width, s.height}, "tensorloom test");
    film = render_window(small_scene().inputs(), s);
    for (int y0 = 0; y0 < s.height; y0 += 16) {  // bands, as the renderer hands them out
      FilmBand band;
      band.rect = {0, y0, s.width, std::min(s.height, y0 + 16)};
      for (int y = band.rect.y0; y < band.rect.y1; ++y)
        for (int x = 0; x < s.width; ++x) band.pixels.push_back(film.at(x, y));
      png.write_band(band);
    }
    png.commit();
  }
  auto in = OIIO::ImageInput::open(path);
  ASSERT_TRUE(in);
  EXPECT_EQ(in->spec().format, OIIO::TypeDesc::UINT8);
  EXPECT_EQ(in->spec().nchannels, 4);
  std::vector<uint8_t> px(static_cast<std::size_t>(s.width * s.height * 4));
  ASSERT_TRUE(in->read_image(0, 0, 0, 4, OIIO::TypeDesc::UINT8, px.data()));
  int opaque_checked = 0;
  for (int y = 0; y < s.height; ++y)
    for (int x = 0; x < s.width; ++x) {
      const FilmPixel& f = film.at(x, y);
      const uint8_t* p = &px[static_cast<std::size_t>((y * s.width + x) * 4)];
      EXPECT_EQ(p[3], static_cast<uint8_t>(std::lround(clamp01(f.a) * 255))) << x << "," << y;
      if (f.a < 1) continue;
      EXPECT_EQ(p[0], static_cast<uint8_t>(std::lround(srgb_reference(f.r) * 255)));
      ++opaque_checked;
    }
  EXPECT_GT(opaque_checked, 4000);
  fs::remove(path);
}

}  // namespace
}  // namespace tl

namespace tl {
namespace {

// compare_exrs against differences placed by hand: the counts, the largest difference and the
// verdicts are known exactly.
std::string write_film(const std::string& name, const std::function<void(FilmBand&)>& edit) {
  ExrHeader h;
  h.width = 10, h.height = 10, h.window = {0, 0, 10, 10};
  h.tile_size = 16;
  FilmBand band;
  band.rect = h.window;
  band.pixels.resize(100);
  for (std::size_t i = 0; i < 100; ++i) {
    FilmPixel& p = band.pixels[i];
    p.r = p.g = p.b = 0.25f, p.a = 1;
    p.cell_id = static_cast<uint32_t>(i % 7);
    p.tau_r = 0.5f;  // Z stays +infinity: equal infinities are no difference
  }
  edit(band);
  const std::string path = temp_path(name);
  ExrWriter w(path, h);
  w.write_band(band);
  w.commit();
  return path;
}

TEST(CompareExrs, CountsWhatDiffersAndJudgesByTheTolerances) {
  const std::string a = write_film("cmp_a.exr", [](FilmBand&) {});
  const std::string b = write_film("cmp_b.exr", [](FilmBand& f) {
    for (int k : {3, 40, 77}) f.pixels[static_cast<std::size_t>(k)].r = 0.75f;  // 3 % over 0.016
    f.pixels[5].g = 0.25f + 0.0078125f;                                         // under it
    f.pixels[9].tau_r = 0.5f + 0.0009765625f;
    f.pixels[11].cell_id = 99, f.pixels[12].cell_id = 98;
  });
  const Comparison c = compare_exrs(a, b, {});
  const auto channel = [&](const std::string& n) {
    return *std::find_if(c.channels.begin(), c.channels.end(),
                         [&](const ChannelDifference& d) { return d.name == n; });
  };
  EXPECT_EQ(channel("R").over, 3u);
  EXPECT_EQ(channel("R").max_abs, 0.5);
  EXPECT_FALSE(channel("R").passes);  // 3 % of the pixels > 1 %
  EXPECT_EQ(channel("G").over, 0u);
  EXPECT_EQ(channel("G").max_abs, 0.0078125);
  EXPECT_TRUE(channel("G").passes);
  EXPECT_EQ(channel("tauR").over, 1u);  // data channels exact
  EXPECT_FALSE(channel("tauR").passes);
  EXPECT_EQ(channel("cell.id").over, 2u);
  EXPECT_EQ(channel("Z").over, 0u);  // both +infinity
  EXPECT_FALSE(c.same());
  ComparisonSettings loose;
  loose.colour_fraction = 0.05;
  loose.tolerance["tauR"] = 1e-3;
  loose.tolerance["cell.id"] = 1;  // an id change counts 1
  EXPECT_TRUE(compare_exrs(a, b, loose).same());
  loose.tolerance["nonsense"] = 1;
  EXPECT_THROW(compare_exrs(a, b, loose), InputError);
  const std::string small = temp_path("cmp_small.exr");
  {
    ExrHeader h;
    h.width = 5, h.height = 5, h.window = {0, 0, 5, 5};
    ExrWriter w(small, h);
    FilmBand band;
    band.rect = h.window;
    band.pixels.resize(25);
    w.write_band(band);
    w.commit();
  }
  EXPECT_THROW(compare_exrs(a, small, {}), InputError);  // other sizes: cannot compare
  // The map of the differences: colour in units of the tolerance where it was placed, data
  // channels beyond theirs marked, nothing elsewhere.
  ComparisonSettings mapped;
  mapped.difference_map = true;
  const Comparison m = compare_exrs(a, b, mapped);
  ASSERT_EQ(m.map.width, 10);
  ASSERT_EQ(m.map.colour.size(), 100u);
  for (std::size_t i = 0; i < 100; ++i) {
    const bool red = i == 3 || i == 40 || i == 77;
    EXPECT_FLOAT_EQ(m.map.colour[i], red      ? 0.5f / 0.016f
                                     : i == 5 ? 0.0078125f / 0.016f
                                              : 0.0f)
        << i;
    EXPECT_EQ(m.map.data[i], i == 9 || i == 11 || i == 12 ? 1 : 0) << i;
  }
  EXPECT_TRUE(c.map.colour.empty());  // not asked: no map
}

}  // namespace
}  // namespace tl
