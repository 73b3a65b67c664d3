// The libpng writer (core/png_file.h) read back by another implementation, OpenImageIO's PNG
// reader: samples at both widths and across them, the chunks its attributes name, and every
// misuse or failure an error text, never a file that looks whole.
#include <gtest/gtest.h>

#include <OpenImageIO/imageio.h>

#include <cstdint>
#include <filesystem>
#include <vector>

#include "core/image_files.h"
#include "core/png_file.h"

namespace tl {
namespace {

namespace fs = std::filesystem;

std::string png_path(const std::string& name) {
  return (fs::temp_directory_path() / ("tl_png_test_" + name + ".png")).string();
}

// A pattern with every byte value in each channel, distinct per channel and row.
std::vector<uint8_t> pattern8(int w, int h, int channels) {
  std::vector<uint8_t> v(static_cast<std::size_t>(w * h * channels));
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = static_cast<uint8_t>((i * 37 + i / 251) & 0xFF);
  return v;
}

// As the plugin opens images: samples as stored, alpha not multiplied in.
std::unique_ptr<OIIO::ImageInput> open_back(const std::string& path) {
  OIIO::ImageSpec config;
  config.attribute("oiio:UnassociatedAlpha", 1);
  auto in = OIIO::ImageInput::open(path, &config);
  EXPECT_TRUE(in) << OIIO::geterror();
  return in;
}

TEST(PngFile, EightBitRgbaReadsBackByteForByteWithItsChunks) {
  const int w = 37, h = 23;  // odd sizes: no row happens to align
  const std::vector<uint8_t> px = pattern8(w, h, 4);
  ImageFileSpec spec{w, h, 4, false, {}};
  spec.attributes = {{"oiio:ColorSpace", std::string("sRGB")},
                     {"oiio:UnassociatedAlpha", 1},
                     {"Software", std::string("tensorloom test")},
                     {"XResolution", 300.0f},
                     {"YResolution", 300.0f},
                     {"ResolutionUnit", std::string("in")},
                     {"tensorloom:provenance", std::string("{\"τ_R\": \"stress — MPa\"}")},
                     {"tensorloom:renderIdentity", std::string("abc-def")},
                     {"png:compressionLevel", 3},
                     {"png:filter", 0x08}};
  const std::string path = png_path("rgba8");
  std::string error;
  auto out = create_png_writer(path, spec, error);
  ASSERT_TRUE(out) << error;
  // Rows in three calls of different lengths, as bands arrive.
  const std::size_t row = static_cast<std::size_t>(w * 4);
  EXPECT_EQ(out->write_rows(0, 5, false, px.data()), "");
  EXPECT_EQ(out->write_rows(5, 6, false, px.data() + 5 * row), "");
  EXPECT_EQ(out->write_rows(6, h, false, px.data() + 6 * row), "");
  EXPECT_EQ(out->close(), "");

  auto in = open_back(path);
  ASSERT_TRUE(in);
  const OIIO::ImageSpec& s = in->spec();
  EXPECT_EQ(s.width, w);
  EXPECT_EQ(s.height, h);
  EXPECT_EQ(s.nchannels, 4);
  EXPECT_EQ(s.format, OIIO::TypeDesc::UINT8);
  EXPECT_EQ(s.get_string_attribute("oiio:ColorSpace"), "sRGB");
  EXPECT_EQ(s.get_string_attribute("Software"), "tensorloom test");
  EXPECT_EQ(s.get_string_attribute("tensorloom:renderIdentity"), "abc-def");
  // UTF-8 text (the provenance holds the scene's descriptions) comes back unchanged (iTXt).
  EXPECT_EQ(s.get_string_attribute("tensorloom:provenance"), "{\"τ_R\": \"stress — MPa\"}");
  EXPECT_NEAR(s.get_float_attribute("XResolution"), 300.0, 0.01);  // 11 811 pixels a metre
  EXPECT_NEAR(s.get_float_attribute("YResolution"), 300.0, 0.01);
  std::vector<uint8_t> back(px.size());
  ASSERT_TRUE(in->read_image(0, 0, 0, 4, OIIO::TypeDesc::UINT8, back.data()));
  EXPECT_EQ(back, px);
  fs::remove(path);
}

// Writes `data` (w × h RGB, 16-bit samples when `sixteen_data`) as a PNG of 8 or 16 bits and
// reads it back with OpenImageIO as `Sample`s.
template <typename Sample, typename Data>
std::vector<Sample> round_trip(const std::string& name, int w, int h, bool sixteen_file,
                               const std::vector<Data>& data) {
  const std::string path = png_path(name);
  std::string error;
  auto out = create_png_writer(path, {w, h, 3, sixteen_file, {}}, error);
  EXPECT_TRUE(out) << error;
  if (!out) return {};
  EXPECT_EQ(out->write_rows(0, h, sizeof(Data) == 2, data.data()), "");
  EXPECT_EQ(out->close(), "");
  auto in = open_back(path);
  if (!in) return {};
  EXPECT_EQ(in->spec().format, sixteen_file ? OIIO::TypeDesc::UINT16 : OIIO::TypeDesc::UINT8);
  std::vector<Sample> back(data.size());
  const OIIO::TypeDesc type = sizeof(Sample) == 2 ? OIIO::TypeDesc::UINT16 : OIIO::TypeDesc::UINT8;
  EXPECT_TRUE(in->read_image(0, 0, 0, 3, type, back.data()));
  in.reset();
  fs::remove(path);
  return back;
}

TEST(PngFile, SixteenBitFilesAndWidthsAcrossDataAndFile) {
  const int w = 9, h = 4;
  // 16-bit data into a 16-bit file: every sample kept (big-endian on disk, native here).
  std::vector<uint16_t> wide(static_cast<std::size_t>(w * h * 3));
  for (std::size_t i = 0; i < wide.size(); ++i) wide[i] = static_cast<uint16_t>(i * 1733 + 1);
  EXPECT_EQ(round_trip<uint16_t>("rgb16", w, h, true, wide), wide);

  // 8-bit data widens by 257; 16-bit data x·257 (a Cairo page's) narrows back to x exactly,
  // and any 16-bit value to its nearest 8-bit step.
  const std::vector<uint8_t> narrow = pattern8(w, h, 3);
  const std::vector<uint16_t> widened = round_trip<uint16_t>("widened", w, h, true, narrow);
  ASSERT_EQ(widened.size(), narrow.size());
  for (std::size_t i = 0; i < widened.size(); ++i) ASSERT_EQ(widened[i], narrow[i] * 257) << i;

  std::vector<uint16_t> steps(wide.size());
  for (std::size_t i = 0; i < steps.size(); ++i)
    steps[i] = static_cast<uint16_t>(i % 2 ? narrow[i] * 257 : wide[i]);
  const std::vector<uint8_t> eight = round_trip<uint8_t>("narrowed", w, h, false, steps);
  ASSERT_EQ(eight.size(), steps.size());
  for (std::size_t i = 0; i < eight.size(); ++i) {
    const long nearest = std::lround(steps[i] / 257.0);
    ASSERT_EQ(eight[i], nearest) << i << ": " << steps[i];
  }
}

TEST(PngFile, MisuseAndFailuresAreErrorTexts) {
  std::string error;
  // An attribute the writer has no chunk for is refused by name, not dropped.
  EXPECT_FALSE(create_png_writer(png_path("unknown"),
                                 {4, 4, 3, false, {{"compression", std::string("zip")}}}, error));
  EXPECT_NE(error.find("'compression'"), std::string::npos) << error;
  EXPECT_FALSE(create_png_writer(png_path("five"), {4, 4, 5, false, {}}, error));
  EXPECT_FALSE(create_png_writer("/nonexistent-folder/x.png", {4, 4, 3, false, {}}, error));
  EXPECT_NE(error.find("cannot create the file"), std::string::npos) << error;

  const std::vector<uint8_t> px = pattern8(4, 4, 3);
  const std::string path = png_path("order");
  auto out = create_png_writer(path, {4, 4, 3, false, {}}, error);
  ASSERT_TRUE(out) << error;
  EXPECT_NE(out->write_rows(1, 2, false, px.data()), "");  // row 0 comes first
  EXPECT_EQ(out->write_rows(0, 2, false, px.data()), "");
  EXPECT_NE(out->close(), "");  // two rows of four: not a whole image
  out.reset();
  fs::remove(path);
}

TEST(PngFile, ThePreviewFormatsPickTheirWriter) {
  // A PNG by libpng (an attribute only the plugin knows is refused: the libpng writer answered);
  // a TIFF through the plugin, which takes it.
  std::string error;
  const ImageFileSpec zip{2, 2, 3, false, {{"compression", std::string("zip")}}};
  EXPECT_FALSE(create_image_writer("a.png", png_path("pick"), zip, error));
  const std::string tif = (fs::temp_directory_path() / "tl_png_test_pick.tif").string();
  auto out = create_image_writer(tif, tif, zip, error);
  ASSERT_TRUE(out) << error;
  const uint8_t px[12] = {};
  EXPECT_EQ(out->write_rows(0, 2, false, px), "");
  EXPECT_EQ(out->close(), "");
  fs::remove(tif);
}

}  // namespace
}  // namespace tl
