// test_suite.h — a regression suite of renders (`tensorloom test DIR`): a folder of scenes and
// their reference EXRs, each scene rendered and compared with its reference channel by channel
// (output/exr_compare.h), into a report folder that suite_report.h turns into a page.
//
// DIR/suite.json lists the tests; references live in DIR/references/NAME.exr unless a test
// names its own. Keys of a test (each also allowed in "defaults", which every test starts from):
//
// | key | meaning | default |
// |---|---|---|
// | `name` | the test's name: letters, digits, `.`, `_`, `-` (its report folder) | required |
// | `scene` | the scene file, relative to the suite folder | required |
// | `reference` | its reference EXR, relative to the suite folder | `references/NAME.exr` |
// | `width`, `height` | the image size in pixels (film.width, film.height) | the scene's |
// | `spp` | samples per pixel (film.spp) | the scene's |
// | `set` | more overrides, `key.path=value` as `render --set` takes them | none |
// | `tolerance` | per data channel an absolute per-pixel tolerance, `{"tauR": 1e-6}` | exact |
// | `colour_tolerance` | per pixel and colour channel | 0.016 |
// | `colour_fraction` | of the pixels that may exceed the colour tolerance | 0.01 |
// | `data_tolerance` | of every float data channel `tolerance` does not name | 0 (exact) |
// | `data_fraction` | of the pixels each data channel may have beyond its tolerance | 0 |
//
//   TestSuite suite = read_test_suite("tests/suite");
//   for (const SuiteTest& t : suite.tests) outcomes.push_back(run_suite_test(t, run));
#pragma once

#include <string>
#include <vector>

#include "output/exr_compare.h"
#include "pipeline/provenance.h"

namespace tl {

struct SuiteTest {
  std::string name;
  std::string scene, reference;        // resolved against the suite's folder
  std::vector<std::string> overrides;  // film.width=…, film.height=…, film.spp=…, then "set"
  ComparisonSettings compare;
};

struct TestSuite {
  std::string dir, manifest;  // the suite's folder and its suite.json
  std::vector<SuiteTest> tests;
};

// `path`: the suite's folder or its manifest. Throws InputError naming the manifest and the key
// for a malformed one (unknown keys, a test without name or scene, two tests of one name, a
// scene that does not exist).
TestSuite read_test_suite(const std::string& path);

struct SuiteRun {
  std::string report_dir;  // each test writes into report_dir/NAME/
  std::string cache_dir;   // empty: nothing cached (each test solves its field afresh)
  std::string software;    // written into the renders' metadata
  bool update = false;     // write the new render as the reference where it differs or is none
  BuildInfo build = {};    // into the renders' provenance (provenance.h)
};

enum class TestStatus {
  kPassed,       // the same as its reference, within the tolerances
  kFailed,       // different
  kNoReference,  // rendered, but there is nothing to compare with (a failure unless updated)
  kUpdated,      // --update: the reference was missing or different and is now the new render
  kError,        // the scene could not be rendered or the two cannot be compared
};
const char* status_name(TestStatus status);  // "passed", "failed", "no reference", …
bool counts_as_failure(TestStatus status);   // kFailed, kNoReference, kError

struct TestOutcome {
  std::string name;
  TestStatus status = TestStatus::kError;
  std::string message;    // the error; what differs; what an update replaced
  Comparison comparison;  // when the render was compared with a reference
  bool compared = false;
  double seconds = 0;
  // Relative to the report folder; empty where there is none.
  std::string new_exr, new_image, reference_image, difference_image;
};

// Renders the test's scene into run.report_dir/NAME/ (new.exr, new.png), compares it with its
// reference (then also reference.png and diff.png there) and, with run.update, replaces the
// reference where it differs. An InputError of the scene or the comparison is the outcome's
// error, not thrown; an interrupt or an internal error is.
TestOutcome run_suite_test(const SuiteTest& test, const SuiteRun& run);

// "R: 3.2 % of pixels over 0.016; cell.id: 12 ids": the channels that differ, "" when none.
std::string describe_differences(const Comparison& comparison);

}  // namespace tl
