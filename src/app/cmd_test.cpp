// tensorloom test DIR — a regression suite (pipeline/test_suite.h): every scene of DIR/suite.json
// rendered and compared with its reference, a line per test and a total, and an HTML report
// (pipeline/suite_report.h); exit 0 when all pass, 1 when any fails, 2 when the suite is bad.
//   tensorloom test tests/suite [--report DIR] [--only NAME]… [--update] [--threads N]
//                                [--cache-dir DIR]
#include <OpenEXR/ImfThreading.h>
#include <tbb/global_control.h>
#include <tbb/info.h>

#include <fmt/core.h>
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <memory>

#include "app/commands.h"
#include "core/error.h"
#include "pipeline/suite_report.h"
#include "pipeline/test_suite.h"

namespace tl {
namespace {

// The tests --only names (all when none), refusing a name the suite does not have.
std::vector<SuiteTest> chosen_tests(const TestSuite& suite, const std::vector<std::string>& only) {
  if (only.empty()) return suite.tests;
  std::vector<SuiteTest> chosen;
  for (const std::string& name : only) {
    const auto t = std::find_if(suite.tests.begin(), suite.tests.end(),
                                [&](const SuiteTest& s) { return s.name == name; });
    if (t == suite.tests.end())
      throw InputError(suite.manifest, "--only " + name, "the suite has no test of that name",
                       "see the names in its \"tests\"");
    chosen.push_back(*t);
  }
  return chosen;
}

void print_outcome(const TestOutcome& o) {
  fmt::print("{:<13} {:<32} {:>6.1f} s{}{}\n", status_name(o.status), o.name, o.seconds,
             o.message.empty() ? "" : "  ", o.message);
  std::fflush(stdout);  // a line as each test ends, also into a pipe (CI's log)
}

}  // namespace

void register_test_command(CLI::App& app) {
  struct State {
    std::string suite, report = "tensorloom-report", cache_dir;
    std::vector<std::string> only;
    bool update = false;
    int threads = 0;
  };
  auto st = std::make_shared<State>();
  CLI::App* cmd = app.add_subcommand(
      "test", "Render a suite of scenes, compare each with its reference, write an HTML report");
  cmd->add_option("suite", st->suite, "The suite's folder (holding suite.json) or its manifest")
      ->required();
  cmd->add_option("--report", st->report, "Where the renders and index.html go")
      ->capture_default_str();
  cmd->add_option("--only", st->only, "Run only this test (repeatable)");
  cmd->add_flag("--update", st->update,
                "Make the new renders the references where they differ (refused under CI)");
  cmd->add_option("--threads", st->threads, "Worker threads (0: all cores)")
      ->check(CLI::Range(0, 1024));
  cmd->add_option("--cache-dir", st->cache_dir,
                  "Cache segmentations and phases there (default: none, each test solves afresh)");
  cmd->callback([st] {
    if (const char* ci = std::getenv("CI"); st->update && ci && *ci)
      throw InputError("", "--update", "references are not rewritten under CI (CI is set)",
                       "update them on a workstation, look at them, and commit them");
    const TestSuite suite = read_test_suite(st->suite);
    const std::vector<SuiteTest> tests = chosen_tests(suite, st->only);
    std::unique_ptr<tbb::global_control> threads;
    if (st->threads > 0)
      threads = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                      st->threads);
    Imf::setGlobalThreadCount(
        static_cast<int>(st->threads > 0 ? st->threads : tbb::info::default_concurrency()));
    std::filesystem::create_directories(st->report);
    SuiteRun run{st->report, st->cache_dir, std::string("tensorloom ") + TENSORLOOM_VERSION,
                 st->update, this_build()};
    std::vector<TestOutcome> outcomes;
    std::size_t failed = 0, updated = 0;
    for (const SuiteTest& t : tests) {
      outcomes.push_back(run_suite_test(t, run));
      print_outcome(outcomes.back());
      failed += counts_as_failure(outcomes.back().status);
      updated += outcomes.back().status == TestStatus::kUpdated;
    }
    write_suite_report(st->report, suite, outcomes);
    fmt::print("{} passed, {}{} failed; report {}\n", outcomes.size() - failed - updated,
               updated ? fmt::format("{} updated, ", updated) : "", failed,
               (std::filesystem::path(st->report) / "index.html").string());
    if (failed > 0) throw CommandExit(1);
  });
}

}  // namespace tl
