// A render's provenance (pipeline/provenance.h): the scene as resolved, read again, is the
// scene rendered (the same hash); a crop's, without its crop, is the whole image's; the inputs
// and the build are compared with those of now.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "core/json_reader.h"
#include "pipeline/provenance.h"
#include "scene/scene_file.h"

namespace fs = std::filesystem;

namespace tl {
namespace {

// Each test its own file: ctest runs them as processes side by side, and one edits its file.
fs::path small_scene_file(const std::string& test) {
  const fs::path dir = fs::absolute("provenance_work") / test;
  fs::create_directories(dir);
  std::ofstream(dir / "small.json")
      << R"({"field": {"builtin": {"resolution": "17"}}, "film": {"width": 24, "spp": 1},
            "layers": [{"preset": "stripe-major"}]})";
  return dir / "small.json";
}

std::string provenance_of(const SceneDesc& scene, const BuildInfo& build) {
  PipelineOptions options;
  options.use_cache = false;
  return render_provenance(*prepare_scene(scene, options), build);
}

TEST(Provenance, TheResolvedSceneReadAgainIsTheSceneRendered) {
  const fs::path file = small_scene_file("resolved");
  const SceneDesc scene = load_scene_file(file.string(), {"film.spp=3", "film.seed=5"});
  const BuildInfo build{"1.2.3", "abcdef", "x86-64"};
  const std::string p = provenance_of(scene, build);
  const nlohmann::json j = parse_json_text(p, "provenance");
  EXPECT_EQ(j["tensorloom"]["revision"], "abcdef");
  EXPECT_EQ(j["scene"]["hash"], scene.hash);
  EXPECT_EQ(j["scene"]["resolved"]["film"]["spp"], 3);                   // the overrides are in it
  EXPECT_FALSE(j["scene"]["resolved"]["layers"][0].contains("preset"));  // expanded
  ASSERT_EQ(j["inputs"].size(), 1u);
  EXPECT_EQ(j["inputs"][0]["bytes"], fs::file_size(file));

  const RecordedRender again = recorded_render("a.exr", p, build);
  EXPECT_EQ(again.scene.hash, scene.hash);
  EXPECT_EQ(again.scene.film.spp, 3);
  EXPECT_TRUE(again.changes.empty()) << again.changes.front();
  EXPECT_EQ(provenance_of(again.scene, build), p);  // and so the same file
}

TEST(Provenance, ChangesSinceTheRenderAreNamed) {
  const fs::path file = small_scene_file("changes");
  const std::string p = provenance_of(load_scene_file(file.string()), BuildInfo{"1", "r1", "v3"});
  const RecordedRender other_build = recorded_render("a.exr", p, BuildInfo{"1", "r2", "v3"});
  ASSERT_EQ(other_build.changes.size(), 1u);
  EXPECT_NE(other_build.changes[0].find("revision r1"), std::string::npos);
  std::ofstream(file, std::ios::app) << "\n";
  const RecordedRender edited = recorded_render("a.exr", p, BuildInfo{"1", "r1", "v3"});
  ASSERT_EQ(edited.changes.size(), 1u);
  EXPECT_NE(edited.changes[0].find("small.json has changed"), std::string::npos);
  EXPECT_THROW(recorded_render("old.exr", "", BuildInfo{}), InputError);
}

TEST(Provenance, ACropWithoutItsCropIsTheWholeImage) {
  const fs::path file = small_scene_file("crop");
  const SceneDesc crop = load_scene_file(file.string(), {"film.crop=[0, 0, 12, 10]"});
  const SceneDesc whole = load_scene_file(file.string());
  const nlohmann::json j =
      parse_json_text(without_crop(provenance_of(crop, BuildInfo{})), "provenance");
  EXPECT_EQ(j["scene"]["hash"], crop.image_hash);
  EXPECT_EQ(j["scene"]["hash"], whole.hash);
  EXPECT_EQ(j.dump(), parse_json_text(provenance_of(whole, BuildInfo{}), "p").dump());
}

}  // namespace
}  // namespace tl
