#include "core/memory_estimate.h"

#include <unistd.h>

#include <cstdio>

#include "core/error.h"

namespace tl {

double physical_memory_bytes() {
  const long pages = ::sysconf(_SC_PHYS_PAGES), size = ::sysconf(_SC_PAGE_SIZE);
  return pages > 0 && size > 0 ? static_cast<double>(pages) * static_cast<double>(size) : 0;
}

void check_memory_estimate(double bytes, const std::string& file, const std::string& place,
                           const std::string& what, const std::string& fix) {
  const double memory = physical_memory_bytes();
  if (memory <= 0 || bytes <= memory) return;
  char text[160];
  std::snprintf(text, sizeof text, " needs about %.1f GB, more than this machine's %.1f GB",
                bytes / 1e9, memory / 1e9);
  throw InputError(file, place, what + text, fix);
}

}  // namespace tl
