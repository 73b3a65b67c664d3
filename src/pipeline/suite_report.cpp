#include "pipeline/suite_report.h"

#include <fmt/core.h>

#include <cmath>
#include <filesystem>
#include <ostream>

#include "core/atomic_file.h"
#include "core/xml_escape.h"

namespace tl {
namespace {

// Plain CSS: a card per test, its pictures at least 256 px wide without smoothing (pixels
// are what a regression compares).
constexpr const char* kStyle = R"(
body { font: 14px/1.4 sans-serif; margin: 1.5em; color: #222; }
header { position: sticky; top: 0; background: #fff; padding: .5em 0; border-bottom: 1px solid #ccc; }
#summary { font-size: 1.2em; font-weight: bold; }
.test { border: 1px solid #ccc; border-left: 6px solid #3a3; margin: 1em 0; padding: .5em 1em; }
.test.failed, .test.no-reference, .test.error { border-left-color: #c22; }
.test.updated { border-left-color: #d90; }
.status { font-weight: bold; text-transform: uppercase; margin-left: .5em; }
.failed .status, .no-reference .status, .error .status { color: #c22; }
.images { display: flex; gap: 1em; flex-wrap: wrap; }
figure { margin: 0; width: 256px; }
img { width: 256px; image-rendering: pixelated; border: 1px solid #999; background: #888; }
img.swap { cursor: pointer; }
figcaption { font-size: .9em; color: #555; }
table { border-collapse: collapse; margin: .5em 0; }
td, th { padding: 1px 8px; text-align: right; border-bottom: 1px solid #eee; }
td:first-child, th:first-child { text-align: left; }
tr.differs { background: #fdd; font-weight: bold; }
body.failures-only .test.passed, body.failures-only .test.updated { display: none; }
.message { white-space: pre-wrap; font-family: monospace; }
)";

// Hover the new render to see the reference in its place, click to keep either; the filter;
// and, once everything has loaded, how many pictures did (read by the browser test).
constexpr const char* kScript = R"(
for (const img of document.querySelectorAll('img.swap')) {
  const show = (which) => { img.src = img.dataset[which]; img.title = which; };
  img.addEventListener('mouseenter', () => { if (!img.dataset.pinned) show('reference'); });
  img.addEventListener('mouseleave', () => { if (!img.dataset.pinned) show('new'); });
  img.addEventListener('click', () => {
    if (img.dataset.pinned) { delete img.dataset.pinned; show('new'); }
    else { img.dataset.pinned = '1'; show('reference'); }
  });
}
document.getElementById('failures-only').addEventListener('change', (e) => {
  document.body.classList.toggle('failures-only', e.target.checked);
});
window.addEventListener('load', () => {
  const images = [...document.images];
  const loaded = images.filter((i) => i.complete && i.naturalWidth > 0).length;
  document.body.dataset.imagesLoaded = loaded;
  document.body.dataset.imagesBroken = images.length - loaded;
});
)";

std::string css_class(TestStatus s) {
  std::string c = status_name(s);
  for (char& ch : c)
    if (ch == ' ') ch = '-';
  return c;
}

std::string number(double v) {
  return std::isfinite(v) ? fmt::format("{:.4g}", v) : "∞";
}

// Open where the test did not pass: the numbers are what a reader of a failure looks at first.
void write_channels(std::ostream& out, const Comparison& c, bool open) {
  out << (open ? "<details open>" : "<details>") << "<summary>channels</summary>\n";
  out << "<table class=\"channels\"><tr><th>channel</th><th>max |d|</th><th>mean |d|</th>"
         "<th>rms</th><th>over tolerance</th><th>tolerance</th></tr>\n";
  for (const ChannelDifference& d : c.channels) {
    const std::string over = d.integer ? fmt::format("{} ids", d.over)
                                       : fmt::format("{:.3g} %", 100 * d.fraction_over());
    out << fmt::format(
        "<tr class=\"{}\" data-channel=\"{}\"><td>{}</td><td>{}</td><td>{}</td><td>{}</td>"
        "<td>{}</td><td>{}</td></tr>\n",
        d.passes ? "same" : "differs", xml_escaped(d.name), xml_escaped(d.name), number(d.max_abs),
        number(d.mean_abs()), number(d.rms()), over, number(d.tolerance));
  }
  out << "</table></details>\n";
}

void write_figure(std::ostream& out, const std::string& src, const std::string& caption,
                  const std::string& attributes = "") {
  if (src.empty()) return;
  out << fmt::format("<figure><img src=\"{}\" alt=\"{}\"{}><figcaption>{}</figcaption></figure>\n",
                     xml_escaped(src), xml_escaped(caption), attributes, caption);
}

void write_test(std::ostream& out, const TestOutcome& o) {
  out << fmt::format("<section class=\"test {}\" id=\"test-{}\" data-status=\"{}\">\n",
                     css_class(o.status), xml_escaped(o.name), status_name(o.status));
  out << fmt::format("<h2>{}<span class=\"status\">{}</span> <small>{:.1f} s</small></h2>\n",
                     xml_escaped(o.name), status_name(o.status), o.seconds);
  if (!o.message.empty()) out << "<p class=\"message\">" << xml_escaped(o.message) << "</p>\n";
  if (o.compared && o.comparison.flip.computed)
    out << fmt::format(
        "<p class=\"flip\">FLIP (perceptual difference of the colour, 0 to 1): "
        "mean <span class=\"flip-mean\">{:.4f}</span>, max {:.4f}</p>\n",
        o.comparison.flip.mean, o.comparison.flip.max);
  out << "<div class=\"images\">\n";
  const std::string swap =
      o.reference_image.empty()
          ? std::string()
          : fmt::format(" class=\"swap\" data-new=\"{}\" data-reference=\"{}\" title=\"new\"",
                        xml_escaped(o.new_image), xml_escaped(o.reference_image));
  write_figure(out, o.new_image,
               o.reference_image.empty() ? "new" : "new (hover: the reference; click: keep it)",
               swap);
  write_figure(out, o.reference_image, "reference");
  write_figure(out, o.difference_image,
               "differences: black same, blue within the colour tolerance, red to yellow "
               "beyond, magenta data only");
  out << "</div>\n";
  if (o.compared) write_channels(out, o.comparison, o.status != TestStatus::kPassed);
  out << "</section>\n";
}

}  // namespace

void write_suite_report(const std::string& report_dir, const TestSuite& suite,
                        const std::vector<TestOutcome>& outcomes) {
  std::size_t failed = 0;
  for (const TestOutcome& o : outcomes) failed += counts_as_failure(o.status);
  const std::string title = "tensorloom test: " + xml_escaped(suite.dir);
  std::filesystem::create_directories(report_dir);
  write_file_atomically(
      (std::filesystem::path(report_dir) / "index.html").string(), [&](std::ostream& out) {
        out << "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" << title
            << "</title>\n<style>" << kStyle << "</style></head>\n";
        out << fmt::format("<body data-passed=\"{}\" data-failed=\"{}\">\n",
                           outcomes.size() - failed, failed);
        out << "<header><h1>" << title << "</h1>\n";
        out << fmt::format("<p id=\"summary\">{} passed, {} failed</p>\n", outcomes.size() - failed,
                           failed);
        out << "<label><input type=\"checkbox\" id=\"failures-only\"> failures only</label>"
               "</header>\n<main>\n";
        for (const TestOutcome& o : outcomes) write_test(out, o);
        out << "</main>\n<script>" << kScript << "</script>\n</body></html>\n";
      });
}

}  // namespace tl
