// process_stats.h — what the benchmark programs report about themselves: wall seconds since a
// start and the peak resident memory of the process so far.
#pragma once

#include <sys/resource.h>

#include <chrono>

namespace tl {

inline double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Peak resident set of this process so far, MB (Linux reports KiB).
inline double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;
}

}  // namespace tl
