#!/usr/bin/env python3
"""Issue 35: `tensorloom test` on a suite with one failing test, and its report read by a real
browser (Debian's chromium, headless): the page's DOM after its script has run lists the
failure with the channels that differ (R, G, B: the changed colour range; no data channel) and
its FLIP mean,
the passing test without any, the totals, and every picture loaded. A screenshot is left in
suite_report_browser/report/screenshot.png to look at.

    suite_report_browser.py TENSORLOOM SOURCE_DIR
"""
import html.parser
import os
import shutil
import subprocess
import sys

TL, SOURCE = sys.argv[1], sys.argv[2]
WORK = os.path.abspath("suite_report_browser")
REPORT = os.path.join(WORK, "report")
FAILING = "fig5a-glyphs-range-changed"


def expect(cond, what):
    if not cond:
        sys.exit("FAILED: " + what)


class Dom(html.parser.HTMLParser):
    """The parts of the report the test reads: <body>'s attributes, per test section its
    status, its table rows (channel, class) and its pictures, and the summary's text."""

    def __init__(self):
        super().__init__()
        self.body, self.sections, self.summary, self._section = {}, {}, "", None
        self._in_summary = self._in_flip = False

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if tag == "body":
            self.body = a
        elif tag == "section":
            self._section = {"status": a.get("data-status"), "rows": {}, "images": []}
            self.sections[a.get("id", "")] = self._section
        elif tag == "tr" and self._section is not None and "data-channel" in a:
            self._section["rows"][a["data-channel"]] = a.get("class")
        elif tag == "img" and self._section is not None:
            self._section["images"].append(a)
        elif tag == "p" and a.get("id") == "summary":
            self._in_summary = True
        elif tag == "span" and a.get("class") == "flip-mean" and self._section is not None:
            self._in_flip = True

    def handle_endtag(self, tag):
        if tag == "p":
            self._in_summary = False

    def handle_data(self, data):
        if self._in_summary:
            self.summary += data
        if self._in_flip:
            self._section["flip"] = float(data)
            self._in_flip = False


def main():
    shutil.rmtree(WORK, ignore_errors=True)
    os.makedirs(WORK)
    suite = os.path.join(SOURCE, "tests", "data", "suite-failing")
    p = subprocess.run([TL, "test", suite, "--report", REPORT, "--threads", "2"],
                       capture_output=True, text=True, timeout=600)
    print(p.stdout, p.stderr)
    expect(p.returncode == 1, f"exit status {p.returncode}, expected 1 (one test fails)")
    expect("1 passed, 1 failed" in p.stdout, "no total line '1 passed, 1 failed'")
    failing_line = [l for l in p.stdout.splitlines() if FAILING in l]
    expect(failing_line and failing_line[0].startswith("failed") and "R: " in failing_line[0],
           "no line saying the failing test failed in R")

    chromium = shutil.which("chromium")
    expect(chromium is not None, "chromium is not installed (tools/setup.sh installs it)")
    url = "file://" + os.path.join(REPORT, "index.html")
    browser = [chromium, "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars",
               "--user-data-dir=" + os.path.join(WORK, "profile"), "--virtual-time-budget=10000"]
    dom_run = subprocess.run(browser + ["--dump-dom", url], capture_output=True, text=True,
                             timeout=120)
    expect(dom_run.returncode == 0 and "<body" in dom_run.stdout,
           "chromium printed no DOM: " + dom_run.stderr[-500:])
    dom = Dom()
    dom.feed(dom_run.stdout)

    expect(dom.body.get("data-passed") == "1" and dom.body.get("data-failed") == "1",
           f"body counts {dom.body}")
    expect(dom.body.get("data-images-loaded") == "6" and dom.body.get("data-images-broken") == "0",
           f"pictures loaded in the browser: {dom.body}")
    expect(dom.summary.strip() == "1 passed, 1 failed", f"summary '{dom.summary}'")
    failed = dom.sections.get("test-" + FAILING)
    passed = dom.sections.get("test-fig5a-glyphs")
    expect(failed is not None and failed["status"] == "failed", f"failing section {failed}")
    expect(passed is not None and passed["status"] == "passed", f"passing section {passed}")
    differs = sorted(ch for ch, cls in failed["rows"].items() if cls == "differs")
    expect(differs == ["B", "G", "R"], f"channels marked as differing: {differs}")
    expect(len(failed["rows"]) > 10, f"rows of the failing test: {failed['rows']}")
    expect(not any(cls == "differs" for cls in passed["rows"].values()), "the passing test differs")
    expect(failed.get("flip", 0) > 0.01 and passed.get("flip") == 0.0,
           f"FLIP means shown: {failed.get('flip')} failing, {passed.get('flip')} passing")
    swap = [i for i in failed["images"] if "data-reference" in i]
    expect(len(swap) == 1 and os.path.isfile(os.path.join(REPORT, swap[0]["data-reference"])),
           f"the new picture's swap to the reference: {swap}")

    shot = os.path.join(REPORT, "screenshot.png")
    subprocess.run(browser + ["--window-size=1200,1600", "--screenshot=" + shot, url],
                   capture_output=True, timeout=120)
    expect(os.path.isfile(shot) and os.path.getsize(shot) > 10000, "no screenshot")
    with open(shot, "rb") as f:
        expect(f.read(8) == b"\x89PNG\r\n\x1a\n", "the screenshot is not a PNG")
    print("suite-report-browser-ok")


main()
