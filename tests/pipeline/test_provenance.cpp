// A render's provenance (pipeline/provenance.h): the scene as resolved, read again, is the
// scene rendered (the same hash); a crop's, without its crop, is the whole image's; the inputs
// and the build are compared with those of now.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "core/json_reader.h"
#include "output/exr_reader.h"
#include "pipeline/provenance.h"
#include "pipeline/write_outputs.h"

#include <Imath/half.h>
#include <iterator>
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

// A field made in memory (the Python module's arrays) in place of the scene's: the provenance
// says so, lists no field file, and a render from it alone is refused, naming what was given.
TEST(Provenance, AFieldGivenInMemoryIsRecordedAndNotRenderedAgain) {
  const fs::path file = small_scene_file("given");
  const SceneDesc scene = load_scene_file(file.string());
  PipelineOptions options;
  options.use_cache = false;
  const std::string p = render_provenance(
      *prepare_scene(scene, load_scene_field(scene.field), "arrays from a test", options),
      BuildInfo{});
  const nlohmann::json j = parse_json_text(p, "provenance");
  EXPECT_EQ(j["field"]["given"], "arrays from a test");
  EXPECT_EQ(j["field"]["digest"],
            parse_json_text(provenance_of(scene, BuildInfo{}), "p")["field"]["digest"]);
  try {
    recorded_render("a.exr", p, BuildInfo{});
    ADD_FAILURE() << "rendered again from a field it does not have";
  } catch (const InputError& e) {
    EXPECT_NE(e.message().find("given in memory (arrays from a test)"), std::string::npos)
        << e.what();
  }
}

// The render held in memory is what write_outputs streams to an EXR, pixel for pixel, and the
// files written from it (OutputRun::rendered) are the files a render writes, byte for byte.
TEST(RenderToMemory, IsTheStreamedRenderAndWritesTheSameFiles) {
  const fs::path dir = small_scene_file("memory").parent_path();
  PipelineOptions options;
  options.use_cache = false;
  const auto prepared = prepare_scene(
      load_scene_file(
          (dir / "small.json").string(),
          {R"(post.blur={"scalar": "tauR", "invert": true, "radius_px": 2, "range": [0.7, 1]})"}),
      options);
  const FilmBand film = render_to_memory(*prepared);
  write_outputs(*prepared, {(dir / "streamed.exr").string()}, OutputRun{});
  OutputRun from_memory;
  from_memory.rendered = &film;
  write_outputs(*prepared, {(dir / "held.exr").string()}, from_memory);
  std::ifstream a(dir / "streamed.exr", std::ios::binary), b(dir / "held.exr", std::ios::binary);
  const std::string sa((std::istreambuf_iterator<char>(a)), {}),
      sb((std::istreambuf_iterator<char>(b)), {});
  EXPECT_FALSE(sa.empty());
  EXPECT_EQ(sa, sb);
  ExrReader reader((dir / "streamed.exr").string());
  FilmBand read;
  read.rect = film.rect;
  read.pixels.resize(film.pixels.size());
  reader.read_band(read);
  for (std::size_t i = 0; i < film.pixels.size(); ++i) {
    ASSERT_EQ(read.pixels[i].tau_r, film.pixels[i].tau_r) << i;
    ASSERT_EQ(read.pixels[i].cell_id, film.pixels[i].cell_id) << i;
    ASSERT_EQ(read.pixels[i].r, static_cast<float>(Imath::half(film.pixels[i].r))) << i;
  }
}

}  // namespace
}  // namespace tl
