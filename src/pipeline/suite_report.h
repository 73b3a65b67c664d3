// suite_report.h — the page of a regression suite's run (`tensorloom test`): per test the new
// render, its reference and their differences side by side (hover the new one to see the
// reference in its place, click to keep it), the numbers per channel with the ones that differ
// marked, and a filter for the failures. One HTML file beside the tests' folders, its pictures
// PNGs there: it opens from the file system, no server.
//
//   write_suite_report("report", suite, outcomes);   // report/index.html
#pragma once

#include <string>
#include <vector>

#include "pipeline/test_suite.h"

namespace tl {

// Writes report_dir/index.html, whole or not at all. The page's <body> carries data-passed,
// data-failed and, once its pictures have loaded, data-images-loaded / data-images-broken (for
// a browser test, and for a reader's script).
void write_suite_report(const std::string& report_dir, const TestSuite& suite,
                        const std::vector<TestOutcome>& outcomes);

}  // namespace tl
