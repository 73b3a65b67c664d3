// bench_args.h — positional arguments of the benchmark programs: `--help` prints the usage and
// exits 0; a bad or out-of-range argument prints what is wrong and the usage and exits 2 (never
// an uncaught exception).
//
//   const BenchArgs args(argc, argv, "render_bench [size=2048]", "what it measures");
//   const int size = args.integer(1, 2048, 16, 65536);
#pragma once

#include <cstdio>
#include <cstdlib>
#include <string>

namespace tl {

class BenchArgs {
 public:
  BenchArgs(int argc, char** argv, const char* usage, const char* what)
      : argc_(argc), argv_(argv), usage_(usage), what_(what) {
    for (int i = 1; i < argc; ++i) {
      const std::string a = argv[i];
      if (a == "--help" || a == "-h") {
        std::printf("usage: %s\n  %s\n", usage_, what_);
        std::exit(0);
      }
    }
  }

  // Argument `index` (1-based) as a whole number in [lo, hi], or `fallback` when absent.
  int integer(int index, int fallback, int lo, int hi) const {
    if (index >= argc_) return fallback;
    const std::string a = argv_[index];
    char* end = nullptr;
    const long v = std::strtol(a.c_str(), &end, 10);
    if (a.empty() || *end != '\0' || v < lo || v > hi)
      fail("argument " + std::to_string(index) + " is '" + a + "', expected a whole number in [" +
           std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return static_cast<int>(v);
  }

  std::string text(int index, const char* fallback) const {
    return index < argc_ ? argv_[index] : fallback;
  }

 private:
  int argc_;
  char** argv_;
  const char* usage_;
  const char* what_;

  [[noreturn]] void fail(const std::string& why) const {
    std::fprintf(stderr, "%s\nusage: %s\n", why.c_str(), usage_);
    std::exit(2);
  }
};

}  // namespace tl
