// Print sizes: two of pixels, dpi and millimetres give the third (worked by hand: 25.4 mm per
// inch), presets are journal and A0 sizes, and conflicts are refused naming the key.
#include <gtest/gtest.h>

#include "core/error.h"
#include "scene/print_size.h"
#include "scene/scene_file.h"

namespace tl {
namespace {

PrintResolution resolve(const PrintRequest& r) {
  return resolve_print_size(r, "s.json", "film");
}

TEST(PrintSize, PixelsAtTheDpiWhenNoPaperSizeIsAsked) {
  PrintRequest r;
  r.width = 1024, r.dpi = 200;
  const PrintResolution p = resolve(r);
  EXPECT_EQ(p.width, 1024);
  EXPECT_EQ(p.height, 0);
  EXPECT_EQ(p.dpi, 200);
  EXPECT_NEAR(pixels_to_mm(p.width, p.dpi), 130.048, 1e-9);  // 1024 / 200 in × 25.4
  EXPECT_EQ(resolve({}).dpi, 300);                           // the default print resolution
}

TEST(PrintSize, PresetsAtTheDpiGiveThePixels) {
  PrintRequest r;
  r.preset = "double-column";  // 178 mm / 25.4 × 300 = 2102.36
  EXPECT_EQ(resolve(r).width, 2102);
  EXPECT_EQ(resolve(r).height, 0);  // from the camera's aspect
  r.preset = "single-column";       // 85 / 25.4 × 300 = 1003.94
  EXPECT_EQ(resolve(r).width, 1004);
  r.preset = "a0-portrait", r.dpi = 150;  // 841 / 25.4 × 150 = 4966.5, 1189 … = 7021.65
  const PrintResolution a0 = resolve(r);
  EXPECT_EQ(a0.width, 4967);
  EXPECT_EQ(a0.height, 7022);
  r.preset = "a0-landscape";
  EXPECT_EQ(resolve(r).width, 7022);
  EXPECT_EQ(resolve(r).height, 4967);
}

TEST(PrintSize, PixelsOnAPaperSizeGiveTheDpi) {
  PrintRequest r;
  r.size_mm = {178, 0}, r.width = 1024;  // 1024 × 25.4 / 178
  EXPECT_NEAR(resolve(r).dpi, 146.1213483, 1e-6);
  r.size_mm = {100, 50}, r.width = 1000, r.height = 500;  // 254 dpi both ways
  EXPECT_NEAR(resolve(r).dpi, 254, 1e-12);
  EXPECT_EQ(resolve(r).height, 500);
  r.height.reset();  // the height follows the paper's aspect
  EXPECT_EQ(resolve(r).height, 500);
}

TEST(PrintSize, ConflictsAreRefusedNamingTheKey) {
  const auto message = [](const PrintRequest& r) {
    try {
      resolve(r);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  PrintRequest all;
  all.size_mm = {178, 0}, all.width = 1024, all.dpi = 300;
  EXPECT_NE(message(all).find("all given"), std::string::npos) << message(all);
  PrintRequest both;
  both.preset = "a0-portrait", both.size_mm = {100, 0};
  EXPECT_NE(message(both).find("film.print"), std::string::npos) << message(both);
  PrintRequest aspect;
  aspect.size_mm = {100, 50}, aspect.width = 1000, aspect.height = 700;
  EXPECT_NE(message(aspect).find("film.height"), std::string::npos) << message(aspect);
  PrintRequest huge;
  huge.preset = "a0-landscape", huge.dpi = 30000;  // 1.4 million pixels across
  EXPECT_NE(message(huge).find("2^20"), std::string::npos) << message(huge);
}

TEST(PrintSize, TheSceneFileResolvesItAndTheDpiReachesPeriodMm) {
  const std::string kDefault = std::string(TL_SOURCE_DIR) + "/scenes/default.json";
  // The default scene gives a width: a preset then fixes the dpi.
  const SceneDesc s = load_scene_file(kDefault, {"film.print=\"single-column\""});
  EXPECT_EQ(s.film.width, 1024);
  EXPECT_NEAR(s.film.dpi, 1024 * 25.4 / 85, 1e-9);
  EXPECT_THROW(load_scene_file(kDefault, {"film.print=\"b5\""}), InputError);
  EXPECT_THROW(load_scene_file(kDefault, {"film.size_mm=[-1, 0]"}), InputError);
  EXPECT_THROW(load_scene_file(kDefault, {"film.size_mm=[80, 0]", "film.dpi=300"}), InputError);
}

}  // namespace
}  // namespace tl
