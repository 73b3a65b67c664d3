// The regression suite (pipeline/test_suite.h): its manifest refused with the key named, and a
// small suite run through its states — no reference, updated, passed, failed on a changed
// colour (naming the channels), refused on another size unless updating — with the files each
// state leaves in the report; and the report's page listing what the run found.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "pipeline/suite_report.h"
#include "pipeline/test_suite.h"

namespace fs = std::filesystem;

namespace tl {
namespace {

// A folder with a suite.json of `manifest` and a small scene (the built-in field on 17², 24 px).
fs::path suite_folder(const std::string& name, const std::string& manifest) {
  const fs::path dir = fs::absolute("test_suite_work") / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ofstream(dir / "suite.json") << manifest;
  std::ofstream(dir / "small.json")
      << R"({"field": {"builtin": {"resolution": "17"}}, "film": {"width": 24, "spp": 1},
            "layers": [{"type": "color", "scalar": "tauR"}, {"type": "stripes", "period_px": 4}]})";
  return dir;
}

// The InputError read_test_suite throws for `manifest`, as "place: message".
std::string refusal(const std::string& manifest) {
  const fs::path dir = suite_folder("refused", manifest);
  try {
    read_test_suite(dir.string());
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), (dir / "suite.json").string());
    return e.place() + ": " + e.message();
  }
  return "accepted";
}

TEST(TestSuite, AManifestIsRefusedNamingTheKey) {
  EXPECT_NE(refusal(R"({"tests": [{"name": "a", "scene": "small.json", "spp": 0}]})")
                .find("tests[0].spp"),
            std::string::npos);
  EXPECT_NE(refusal(R"({"tests": [{"name": "a", "scene": "small.json", "tolerence": {}}]})")
                .find("tolerence"),
            std::string::npos);
  EXPECT_NE(refusal(R"({"tests": [{"name": "a", "scene": "small.json",
                                   "tolerance": {"tauR": -1}}]})")
                .find("tests[0].tolerance.tauR"),
            std::string::npos);
  EXPECT_NE(refusal(R"({"tests": [{"name": "a", "scene": "missing.json"}]})").find("no scene file"),
            std::string::npos);
  EXPECT_NE(
      refusal(R"({"tests": [{"name": "../a", "scene": "small.json"}]})").find("not a test name"),
      std::string::npos);
  EXPECT_NE(refusal(R"({"tests": [{"name": "a", "scene": "small.json"},
                                  {"name": "a", "scene": "small.json"}]})")
                .find("tests[1].name: a second test"),
            std::string::npos);
  EXPECT_NE(refusal(R"({"tests": []})").find("tests: expected a non-empty list"),
            std::string::npos);
  EXPECT_NE(refusal(R"({"defaults": {"scene": "small.json"}, "tests": [{"name": "a"}]})")
                .find("defaults"),
            std::string::npos);
}

TEST(TestSuite, DefaultsApplyAndTestsAddTheirOwn) {
  const fs::path dir = suite_folder("defaults", R"({
    "defaults": {"width": 32, "spp": 2, "set": ["film.seed=3"], "tolerance": {"tauR": 0.5},
                 "data_tolerance": 1e-4, "data_fraction": 0.002},
    "tests": [{"name": "a", "scene": "small.json", "height": 16, "set": ["film.spp=1"],
               "colour_fraction": 0.5},
              {"name": "b", "scene": "small.json", "reference": "elsewhere/b.exr"}]})");
  const TestSuite suite = read_test_suite((dir / "suite.json").string());
  ASSERT_EQ(suite.tests.size(), 2u);
  const SuiteTest& a = suite.tests[0];
  EXPECT_EQ(a.overrides, (std::vector<std::string>{"film.width=32", "film.height=16", "film.spp=2",
                                                   "film.seed=3", "film.spp=1"}));
  EXPECT_EQ(a.reference, (dir / "references" / "a.exr").string());
  EXPECT_EQ(a.compare.tolerance.at("tauR"), 0.5);
  EXPECT_EQ(a.compare.colour_fraction, 0.5);
  EXPECT_EQ(a.compare.data_tolerance, 1e-4);
  EXPECT_EQ(a.compare.data_fraction, 0.002);
  EXPECT_EQ(suite.tests[1].reference, (dir / "elsewhere" / "b.exr").string());
  EXPECT_EQ(suite.tests[1].compare.colour_fraction, 0.01);
}

TestOutcome run_one(const fs::path& dir, bool update, const std::vector<std::string>& more = {}) {
  TestSuite suite = read_test_suite(dir.string());
  SuiteTest t = suite.tests.at(0);
  t.overrides.insert(t.overrides.end(), more.begin(), more.end());
  return run_suite_test(t, SuiteRun{(dir / "report").string(), "", "tensorloom test", update});
}

TEST(TestSuite, ATestGoesFromNoReferenceToUpdatedToPassedToFailed) {
  const fs::path dir =
      suite_folder("states", R"({"tests": [{"name": "small", "scene": "small.json"}]})");
  const fs::path reference = dir / "references" / "small.exr", report = dir / "report" / "small";

  const TestOutcome none = run_one(dir, false);
  EXPECT_EQ(none.status, TestStatus::kNoReference) << none.message;
  EXPECT_TRUE(counts_as_failure(none.status));
  EXPECT_TRUE(fs::exists(report / "new.exr") && fs::exists(report / "new.png"));
  EXPECT_FALSE(fs::exists(reference));

  const TestOutcome made = run_one(dir, true);
  EXPECT_EQ(made.status, TestStatus::kUpdated) << made.message;
  EXPECT_NE(made.message.find("new reference"), std::string::npos);
  ASSERT_TRUE(fs::exists(reference));

  const TestOutcome same = run_one(dir, false);
  EXPECT_EQ(same.status, TestStatus::kPassed) << same.message;
  EXPECT_TRUE(same.compared);
  EXPECT_EQ(same.reference_image, "small/reference.png");
  EXPECT_TRUE(fs::exists(report / "reference.png") && fs::exists(report / "diff.png"));

  // Another colour between the stripes: the colour differs, the data channels do not.
  const TestOutcome recoloured = run_one(dir, false, {"layers.1.background=[1, 0, 0, 1]"});
  EXPECT_EQ(recoloured.status, TestStatus::kFailed);
  EXPECT_NE(recoloured.message.find("R: "), std::string::npos) << recoloured.message;
  EXPECT_EQ(recoloured.message.find("tauR"), std::string::npos) << recoloured.message;

  // Another size cannot be compared: an error, unless the reference is being replaced.
  const TestOutcome larger = run_one(dir, false, {"film.width=30"});
  EXPECT_EQ(larger.status, TestStatus::kError);
  EXPECT_FALSE(fs::exists(report / "diff.png"));  // the last run's pictures are gone
  const TestOutcome replaced = run_one(dir, true, {"film.width=30"});
  EXPECT_EQ(replaced.status, TestStatus::kUpdated) << replaced.message;
  EXPECT_NE(replaced.message.find("replaced"), std::string::npos);
  EXPECT_EQ(run_one(dir, false, {"film.width=30"}).status, TestStatus::kPassed);
}

TEST(TestSuite, TheReportListsEveryTestWithItsStatus) {
  const fs::path dir =
      suite_folder("report", R"({"tests": [{"name": "small", "scene": "small.json"}]})");
  const TestSuite suite = read_test_suite(dir.string());
  TestOutcome passed, failed;
  passed.name = "p<1>", passed.status = TestStatus::kPassed;
  failed.name = "f", failed.status = TestStatus::kFailed, failed.message = "R: 5 % of pixels";
  write_suite_report((dir / "report").string(), suite, {passed, failed});
  std::ifstream in(dir / "report" / "index.html");
  std::stringstream page;
  page << in.rdbuf();
  const std::string html = page.str();
  EXPECT_NE(html.find("data-passed=\"1\" data-failed=\"1\""), std::string::npos);
  EXPECT_NE(html.find("1 passed, 1 failed"), std::string::npos);
  EXPECT_NE(html.find("id=\"test-p&lt;1&gt;\""), std::string::npos);  // names escaped
  EXPECT_NE(html.find("data-status=\"failed\""), std::string::npos);
  EXPECT_NE(html.find("R: 5 % of pixels"), std::string::npos);
}

}  // namespace
}  // namespace tl
