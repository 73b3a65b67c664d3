// Scene files: the default scene loads, overrides and presets apply, and every class of mistake
// gives its own message naming the key path (a table of cases).
#include <gtest/gtest.h>

#include "common/layers.h"

#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "pipeline/camera_setup.h"
#include "scene/scene_file.h"

namespace tl {
namespace {

using testing::as;

const std::string kScenes = std::string(TL_SOURCE_DIR) + "/scenes";

TEST(SceneFile, DefaultSceneLoadsWithItsPresets) {
  const SceneDesc s = load_scene_file(kScenes + "/default.json");
  EXPECT_TRUE(s.field.file.empty());
  EXPECT_EQ(s.field.builtin.load, "two-point");
  ASSERT_EQ(s.layers.size(), 2u);
  EXPECT_TRUE(std::holds_alternative<ScalarColorLayer>(s.layers[0].kind));
  EXPECT_EQ(as<ScalarColorLayer>(s.layers[0]).scalar, Scalar::kTauR);
  EXPECT_TRUE(std::holds_alternative<StripeLayer>(s.layers[1].kind));
  EXPECT_EQ(as<StripeLayer>(s.layers[1]).color.rgb.r, 0.02);   // from the preset
  EXPECT_EQ(as<StripeLayer>(s.layers[1]).scale.period_px, 9);  // the scene's entry overrides it
  EXPECT_EQ(as<StripeLayer>(s.layers[1]).background.a, 0.0);   // and this
  EXPECT_EQ(as<StripeLayer>(s.layers[1]).scale.frequency, FrequencyMode::kEigenvalue);
  EXPECT_FALSE(s.look_for.empty());
  EXPECT_EQ(s.output.files, (std::vector<std::string>{"default.exr", "default.png"}));
  EXPECT_EQ(s.hash.size(), 16u);
}

TEST(SceneFile, OverridesApplyBeforeValidation) {
  const SceneDesc a = load_scene_file(kScenes + "/default.json");
  const SceneDesc s = load_scene_file(
      kScenes + "/default.json",
      {"film.spp=16", "film.crop=[0,0,8,8]", "layers.1.period_px=12", "camera.type=perspective"});
  EXPECT_EQ(s.film.spp, 16);
  ASSERT_TRUE(s.film.crop);
  EXPECT_EQ(s.film.crop->x1, 8);
  EXPECT_EQ(as<StripeLayer>(s.layers[1]).scale.period_px, 12);
  EXPECT_TRUE(s.camera.perspective);
  EXPECT_NE(s.hash, a.hash);  // the hash covers what was rendered
}

TEST(SceneFile, DefaultCameraFramesTheDomain) {
  SceneDesc s = load_scene_file(kScenes + "/default.json", {"film.width=200", "camera.margin=0"});
  TensorField2 f;
  f.mesh.points = {{-1, -0.5}, {1, -0.5}, {1, 0.5}, {-1, 0.5}};
  const Framing fr = frame_scene(s, f);
  EXPECT_EQ(fr.width, 200);
  EXPECT_EQ(fr.height, 100);  // the domain's aspect ratio
  // The left edge of the domain is the left edge of the image.
  const RayWithDifferentials r = fr.camera.generate(0, 50);
  EXPECT_NEAR(r.ray.origin.x, -1, 1e-12);
  EXPECT_NEAR(r.ray.origin.y, 0, 1e-12);
}

struct BadScene {
  const char* name;
  std::vector<std::string> overrides;  // applied to default.json
  const char* place;                   // expected key path
  const char* message;                 // expected part of the message
};

class SceneErrors : public ::testing::TestWithParam<BadScene> {};

TEST_P(SceneErrors, NameTheKeyPathAndWhatWasExpected) {
  const BadScene& c = GetParam();
  try {
    const SceneDesc s = load_scene_file(kScenes + "/default.json", c.overrides);
    if (std::string(c.place) == "film.crop") {  // checked once the image size is known
      TensorField2 f;
      f.mesh.points = {{-1, -1}, {1, 1}};
      frame_scene(s, f);
    }
    FAIL() << "no error for " << c.name;
  } catch (const InputError& e) {
    EXPECT_EQ(e.place(), c.place) << e.what();
    EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(".json"), std::string::npos) << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(
    Table, SceneErrors,
    ::testing::Values(
        BadScene{"negative spp", {"film.spp=-4"}, "film.spp", "expected a positive integer"},
        BadScene{"spp of the wrong type", {"film.spp=\"many\""}, "film.spp", "got \"many\""},
        BadScene{"unknown key", {"film.sp=4"}, "film.sp", "did you mean \"spp\""},
        BadScene{"unknown top-level key", {"camra={}"}, "camra", "did you mean \"camera\""},
        BadScene{"unknown enum",
                 {"camera.type=fisheye"},
                 "camera.type",
                 "expected one of orthographic, perspective"},
        BadScene{"object expected", {"film=3"}, "film", "expected an object"},
        BadScene{"embree kernels",
                 {"film.embree_kernels=sse2"},
                 "film.embree_kernels",
                 "expected one of avx2, native"},
        BadScene{"range", {"camera.fov_degrees=180"}, "camera.fov_degrees", "(0, 179]"},
        BadScene{"phase memory",
                 {"film.phase_memory_mb=0"},
                 "film.phase_memory_mb",
                 "expected a number in [1, "},
        BadScene{"list length", {"camera.eye=[0,1]"}, "camera.eye", "list of 3 numbers"},
        BadScene{"zero up vector", {"camera.up=[0,0,0]"}, "camera.up", "up vector is zero"},
        BadScene{"crop outside",
                 {"film.width=64", "film.crop=[0,0,65,10]"},
                 "film.crop",
                 "not a non-empty part of the 64x64 image"},
        BadScene{"fractional crop", {"film.crop=[0,0,1.5,10]"}, "film.crop", "whole pixel"},
        BadScene{"layer kind",
                 {"layers.0={\"type\":\"plaid\"}"},
                 "layers.0.type",
                 "expected one of debug, color, stripes, weave"},
        BadScene{"layer without type", {"layers.0={}"}, "layers.0.type", "needs a type"},
        BadScene{"layer key of another kind",
                 {"layers.0.period_px=3"},
                 "layers.0.period_px",
                 "unknown key"},
        BadScene{"stripe width", {"layers.1.line_width=1"}, "layers.1.line_width", "(0, 1)"},
        BadScene{"mapping not positive",
                 {"layers.1.mapping={\"a\":0.2,\"sigma\":0.5}"},
                 "layers.1.mapping",
                 "choose a > |σ|"},
        BadScene{"unknown preset",
                 {"layers.1.preset=stripe-majr"},
                 "layers.1.preset",
                 "did you mean \"stripe-major\""},
        BadScene{"layers not a list", {"layers={}"}, "layers", "expected a list of layers"},
        BadScene{"background alpha",
                 {"film.background=[1,1,1,2]"},
                 "film.background",
                 "alpha in [0, 1]"},
        BadScene{"field file and builtin", {"field.file=\"a.vtu\""}, "field", "not both"},
        BadScene{"compression",
                 {"output.compression=lzw"},
                 "output.compression",
                 "expected one of none, zip"},
        BadScene{"field scale not positive",
                 {"field.lambda_ref=0"},
                 "field.lambda_ref",
                 "expected \"auto\" or a number in (0,"},
        BadScene{"field scale a word",
                 {"field.relative_shear_constant=\"big\""},
                 "field.relative_shear_constant",
                 "expected \"auto\" or a number"},
        BadScene{"colour by an unknown scalar",
                 {"layers.1.color={\"scalar\":\"sigma\"}"},
                 "layers.1.color.scalar",
                 "expected one of lambda1"},
        BadScene{"colour key of a scalar colour",
                 {"layers.1.color={\"scalar\":\"tau\",\"maps\":\"viridis\"}"},
                 "layers.1.color.maps",
                 "did you mean \"map\""},
        BadScene{"glyph shape",
                 {"glyphs={\"shape\":\"cube\"}"},
                 "glyphs.shape",
                 "expected one of ellipsoid, superquadric, cross"},
        BadScene{"cross glyphs sized by Eq. 2",
                 {"glyphs={\"shape\":\"cross\",\"radii\":\"eq2\"}"},
                 "glyphs.radii",
                 "cross glyphs are sized by the eigenvalues"},
        BadScene{"cross key on ellipsoids",
                 {"glyphs={\"line_width_px\":3}"},
                 "glyphs.line_width_px",
                 "is a key of cross glyphs"},
        BadScene{"trajectory direction",
                 {"layers.1={\"type\":\"trajectories\",\"direction\":\"shear\"}"},
                 "layers.1.direction",
                 "expected one of major, minor, both"},
        BadScene{"trajectory separation twice",
                 {"layers.1={\"type\":\"trajectories\",\"separation\":0.05,"
                  "\"separation_mm\":3}"},
                 "layers.1.separation_mm",
                 "not both"},
        BadScene{"segmentation key",
                 {"segmentation.refine.acuracy=0.2"},
                 "segmentation.refine.acuracy",
                 "did you mean \"accuracy\""}),
    [](const ::testing::TestParamInfo<BadScene>& param_info) {
      std::string n = param_info.param.name;
      for (char& ch : n)
        if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
      return n;
    });

// The field's scale and the pattern colours as the scene gives them.
TEST(SceneFile, FieldScaleAndPatternColoursAreRead) {
  const SceneDesc a = load_scene_file(kScenes + "/default.json");
  EXPECT_FALSE(a.field.scale.lambda_ref);  // "auto" by default
  const SceneDesc s = load_scene_file(
      kScenes + "/default.json",
      {"field.lambda_ref=250", "field.relative_shear_constant=\"auto\"",
       "layers.1.color={\"scalar\":\"lambda2\",\"map\":\"cividis\",\"range\":[-1,1]}",
       "glyphs={\"shape\":\"superquadric\",\"sharpness\":2}"});
  EXPECT_EQ(s.field.scale.lambda_ref, 250);
  EXPECT_FALSE(s.field.scale.relative_shear_constant);
  const PatternColor& c = as<StripeLayer>(s.layers[1]).color;
  ASSERT_TRUE(c.by_scalar);
  EXPECT_EQ(c.by_scalar->scalar, Scalar::kLambda2);
  EXPECT_EQ(c.by_scalar->map, ColorMap::kCividis);
  EXPECT_EQ(c.by_scalar->lo, -1);
  ASSERT_TRUE(s.glyphs);
  EXPECT_EQ(s.glyphs->placement.shape, GlyphShape::kSuperquadric);
  EXPECT_EQ(s.glyphs->placement.sharpness, 2);
  // Cross glyphs take the eigenvalues as radii, and their own keys.
  const SceneDesc x = load_scene_file(
      kScenes + "/default.json",
      {"glyphs={\"shape\":\"cross\",\"line_width_px\":3,\"tension_color\":[1,0,0]}",
       "layers.1={\"type\":\"trajectories\",\"direction\":\"minor\",\"separation_mm\":3}"});
  EXPECT_EQ(x.glyphs->placement.shape, GlyphShape::kCross);
  EXPECT_TRUE(x.glyphs->placement.eigenvalue_radii);
  EXPECT_EQ(x.glyphs->style.cross.line_width_px, 3);
  EXPECT_EQ(x.glyphs->style.cross.tension_color.r, 1);
  const TrajectoryLayer& t = as<TrajectoryLayer>(x.layers[1]);
  EXPECT_EQ(t.fields, std::vector<EigenField>{EigenField::kMinor});
  EXPECT_EQ(t.separation_mm, 3);
  // The component order of a field file (tensor_components.h) is carried to the reader.
  const SceneDesc fem =
      load_scene_file(kScenes + "/fem-plate-hole.json", {"field.components=\"xx,yy,xy\""});
  EXPECT_EQ(fem.field.components, "xx,yy,xy");
  EXPECT_EQ(fem.field.array, "stress");
}

TEST(SceneFile, MalformedOverridesAreRefused) {
  nlohmann::json j = nlohmann::json::object();
  EXPECT_THROW(apply_override(j, "film.spp"), InputError);
  EXPECT_THROW(apply_override(j, "=3"), InputError);
  EXPECT_THROW(apply_override(j, "film..spp=3"), InputError);
  j["layers"] = nlohmann::json::array();
  EXPECT_THROW(apply_override(j, "layers.2.view=st"), InputError);
  apply_override(j, "film.crop=[1,2,3,4]");
  EXPECT_EQ(j["film"]["crop"][3], 4);
  apply_override(j, "camera.type=perspective");  // not JSON: a string
  EXPECT_EQ(j["camera"]["type"], "perspective");
}

TEST(SceneFile, AMistakeInsideAPresetNamesThePresetFile) {
  const auto dir = std::filesystem::temp_directory_path() / "tl_preset_test";
  std::filesystem::create_directories(dir / "materials");
  std::ofstream(dir / "materials" / "broken.json") << R"({"type": "stripes", "perod_px": 3})";
  std::ofstream(dir / "scene.json") << R"({"layers": [{"preset": "broken"}]})";
  try {
    load_scene_file((dir / "scene.json").string());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(e.file().find("broken.json"), std::string::npos) << e.what();
    EXPECT_EQ(e.place(), "perod_px");
  }
  std::filesystem::remove_all(dir);
}

TEST(SceneFile, SyntaxErrorsNameTheLine) {
  const auto path = std::filesystem::temp_directory_path() / "tl_bad_scene.json";
  std::ofstream(path) << "{\n  \"film\": {\"spp\": 4,}\n}\n";
  try {
    load_scene_file(path.string());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("line 2"), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace tl
