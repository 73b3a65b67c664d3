#include "pipeline/test_suite.h"

#include <fmt/core.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <set>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/json_reader.h"
#include "output/difference_png.h"
#include "output/exr_preview.h"
#include "pipeline/prepared_scene.h"
#include "pipeline/write_outputs.h"
#include "scene/scene_file.h"

namespace fs = std::filesystem;

namespace tl {
namespace {

// What a test takes from "defaults" and from its own object, before the names are resolved.
struct TestKeys {
  std::string name, scene, reference;
  int width = 0, height = 0, spp = 0;
  std::vector<std::string> sets;
  ComparisonSettings compare;
};

// The keys of the table in the header, read from one object (a test, or "defaults").
void read_test_keys(const nlohmann::json& object, JsonReader& r, TestKeys& k) {
  r.string("name", k.name);
  r.string("scene", k.scene);
  r.string("reference", k.reference);
  r.integer("width", k.width, 1, 1 << 16);
  r.integer("height", k.height, 1, 1 << 16);
  r.integer("spp", k.spp, 1, 65536);
  std::vector<std::string> sets;
  r.string_list("set", sets, {});
  k.sets.insert(k.sets.end(), sets.begin(), sets.end());
  r.number("colour_tolerance", k.compare.colour_tolerance, 0, 1);
  r.number("colour_fraction", k.compare.colour_fraction, 0, 1);
  r.number("data_tolerance", k.compare.data_tolerance, 0, 1e300);
  r.number("data_fraction", k.compare.data_fraction, 0, 1);
  if (r.has_object("tolerance")) {
    JsonReader t = r.object("tolerance");
    for (const auto& [channel, value] : object.at("tolerance").items()) {
      double v = 0;
      t.number(channel.c_str(), v, 0, 1e300);
      k.compare.tolerance[channel] = v;
    }
    t.finish();
  } else if (r.has("tolerance")) {
    r.object("tolerance");  // refuses what is not an object, naming the key
  }
  r.finish();
}

bool is_test_name(const std::string& s) {
  return !s.empty() && s.front() != '.' &&
         s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789._-") ==
             std::string::npos;
}

SuiteTest resolve(const TestKeys& k, const TestSuite& suite, const std::string& place) {
  if (!is_test_name(k.name))
    throw InputError(suite.manifest, place + ".name",
                     k.name.empty() ? std::string("a test needs a name")
                                    : fmt::format("'{}' is not a test name", k.name),
                     "letters, digits, '.', '_' and '-' (it names the test's folder)");
  if (k.scene.empty())
    throw InputError(suite.manifest, place + ".scene",
                     fmt::format("test '{}' names no scene", k.name),
                     "\"scene\": a scene file, relative to the suite's folder");
  SuiteTest t;
  t.name = k.name;
  t.scene = (fs::path(suite.dir) / k.scene).lexically_normal().string();
  if (!fs::is_regular_file(t.scene))
    throw InputError(suite.manifest, place + ".scene", "no scene file " + t.scene,
                     "name a scene relative to " + suite.dir);
  t.reference = (fs::path(suite.dir) /
                 (k.reference.empty() ? fmt::format("references/{}.exr", k.name) : k.reference))
                    .lexically_normal()
                    .string();
  if (k.width) t.overrides.push_back(fmt::format("film.width={}", k.width));
  if (k.height) t.overrides.push_back(fmt::format("film.height={}", k.height));
  if (k.spp) t.overrides.push_back(fmt::format("film.spp={}", k.spp));
  t.overrides.insert(t.overrides.end(), k.sets.begin(), k.sets.end());
  t.compare = k.compare;
  return t;
}

}  // namespace

TestSuite read_test_suite(const std::string& path) {
  TestSuite suite;
  const bool folder = fs::is_directory(path);
  suite.manifest = folder ? (fs::path(path) / "suite.json").string() : path;
  const fs::path dir = folder ? fs::path(path) : fs::path(path).parent_path();
  suite.dir = dir.empty() ? fs::path(".").string() : dir.string();
  if (!fs::is_regular_file(suite.manifest))
    throw InputError(suite.manifest, "", "no suite manifest",
                     "a suite is a folder with a suite.json listing its tests (docs/testing.md)");
  const nlohmann::json j = parse_json_file(suite.manifest);
  JsonReader top(j, "", suite.manifest);
  TestKeys defaults;
  if (top.has("defaults")) {
    JsonReader d = top.object("defaults");
    read_test_keys(j.at("defaults"), d, defaults);
    if (!defaults.name.empty() || !defaults.scene.empty() || !defaults.reference.empty())
      throw InputError(suite.manifest, "defaults", "name, scene and reference are a test's own",
                       "set them in each test");
  }
  top.accept("tests");
  top.finish();
  if (!j.contains("tests") || !j.at("tests").is_array() || j.at("tests").empty())
    throw InputError(suite.manifest, "tests", "expected a non-empty list of tests",
                     "\"tests\": [{\"name\": \"fig4a\", \"scene\": \"fig4a.json\"}]");
  std::set<std::string> names;
  for (std::size_t i = 0; i < j.at("tests").size(); ++i) {
    const std::string place = fmt::format("tests[{}]", i);
    TestKeys k = defaults;
    JsonReader r(j.at("tests")[i], place, suite.manifest);
    read_test_keys(j.at("tests")[i], r, k);
    SuiteTest t = resolve(k, suite, place);
    if (!names.insert(t.name).second)
      throw InputError(suite.manifest, place + ".name",
                       fmt::format("a second test named '{}'", t.name),
                       "give each test its own name");
    suite.tests.push_back(std::move(t));
  }
  return suite;
}

const char* status_name(TestStatus status) {
  switch (status) {
    case TestStatus::kPassed:
      return "passed";
    case TestStatus::kFailed:
      return "failed";
    case TestStatus::kNoReference:
      return "no reference";
    case TestStatus::kUpdated:
      return "updated";
    case TestStatus::kError:
      return "error";
  }
  return "error";
}

bool counts_as_failure(TestStatus status) {
  return status == TestStatus::kFailed || status == TestStatus::kNoReference ||
         status == TestStatus::kError;
}

std::string describe_differences(const Comparison& c) {
  std::string out;
  for (const ChannelDifference& d : c.channels) {
    if (d.passes) continue;
    if (!out.empty()) out += "; ";
    out += d.integer ? fmt::format("{}: {} ids", d.name, d.over)
                     : fmt::format("{}: {:.3g} % of pixels over {:.3g} (max {:.3g})", d.name,
                                   100 * d.fraction_over(), d.tolerance, d.max_abs);
  }
  return out;
}

namespace {

// The reference replaced by the new render, whole or not at all.
void replace_reference(const std::string& rendered, const std::string& reference) {
  fs::create_directories(fs::path(reference).parent_path());
  write_file_atomically(
      reference,
      [&](std::ostream& out) {
        std::ifstream in(rendered, std::ios::binary);
        out << in.rdbuf();
      },
      false);
}

// Renders the test's scene to new.exr in its folder of the report, and its preview new.png.
void render_test(const SuiteTest& test, const SuiteRun& run, const fs::path& folder) {
  const SceneDesc scene = load_scene_file(test.scene, test.overrides);
  PipelineOptions options;
  options.use_cache = !run.cache_dir.empty();
  options.cache_dir = run.cache_dir;
  const std::unique_ptr<PreparedScene> prepared = prepare_scene(scene, options);
  OutputRun out;
  out.software = run.software;
  out.build = run.build;
  write_outputs(*prepared, {(folder / "new.exr").string()}, out);
  // Drawn from the EXR as the reference is, so that equal renders show equal pictures (the
  // render's own PNG is encoded from the film before its colour is rounded to half).
  write_preview_of_exr((folder / "new.exr").string(), (folder / "new.png").string(), run.software);
}

// Compares the new render with the reference, and draws both and their differences.
void compare_test(const SuiteTest& test, const SuiteRun& run, const fs::path& folder,
                  TestOutcome& o) {
  ComparisonSettings settings = test.compare;
  settings.difference_map = true;
  o.comparison = compare_exrs((folder / "new.exr").string(), test.reference, settings);
  o.compared = true;
  write_difference_png(o.comparison.map, (folder / "diff.png").string());
  write_preview_of_exr(test.reference, (folder / "reference.png").string(), run.software);
  o.reference_image = o.name + "/reference.png";
  o.difference_image = o.name + "/diff.png";
  o.status = o.comparison.same() ? TestStatus::kPassed : TestStatus::kFailed;
  o.message = describe_differences(o.comparison);
}

}  // namespace

TestOutcome run_suite_test(const SuiteTest& test, const SuiteRun& run) {
  const auto t0 = std::chrono::steady_clock::now();
  TestOutcome o;
  o.name = test.name;
  const fs::path folder = fs::path(run.report_dir) / test.name;
  try {
    fs::create_directories(folder);
    for (const char* stale : {"new.exr", "new.png", "reference.png", "diff.png"})
      fs::remove(folder / stale);  // a previous run's pictures are not this run's
    render_test(test, run, folder);
    o.new_exr = test.name + "/new.exr";
    o.new_image = test.name + "/new.png";
    if (fs::exists(test.reference)) {
      try {
        compare_test(test, run, folder, o);
      } catch (const InputError& e) {  // cannot compare (another size, other channels)
        if (!run.update) throw;
        o.status = TestStatus::kFailed, o.message = e.what();
      }
    } else {
      o.status = TestStatus::kNoReference;
      o.message = "no reference " + test.reference;
    }
    if (run.update && o.status != TestStatus::kPassed) {
      replace_reference((folder / "new.exr").string(), test.reference);
      o.message = o.status == TestStatus::kNoReference
                      ? "new reference " + test.reference
                      : "replaced " + test.reference + " (it differed: " + o.message + ")";
      o.status = TestStatus::kUpdated;
    }
  } catch (const InputError& e) {
    o.status = TestStatus::kError;
    o.message = e.what();
  } catch (const fs::filesystem_error& e) {
    o.status = TestStatus::kError;
    o.message = e.what();
  }
  o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return o;
}

}  // namespace tl
