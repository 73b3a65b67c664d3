#include "pipeline/cache_folder.h"

#include <algorithm>
#include <chrono>

namespace tl {
namespace fs = std::filesystem;

namespace {

// "segmentation", "cells" or "phase" for a cache file's name, "" for anything else.
std::string stage_of(const std::string& name) {
  if (name.size() < 5 || name.compare(name.size() - 4, 4, ".bin") != 0) return "";
  for (const char* stage : {"segmentation", "cells", "phase"}) {
    const std::string prefix = std::string(stage) + "-";
    if (name.rfind(prefix, 0) == 0) return stage;
  }
  return "";
}

}  // namespace

std::vector<CacheEntry> list_cache(const std::string& dir) {
  std::vector<CacheEntry> entries;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string stage = stage_of(it->path().filename().string());
    std::error_code e;
    if (stage.empty() || !it->is_regular_file(e)) continue;
    CacheEntry c{it->path().string(), stage, it->file_size(e), it->last_write_time(e)};
    if (!e) entries.push_back(std::move(c));
  }
  std::sort(entries.begin(), entries.end(), [](const CacheEntry& a, const CacheEntry& b) {
    return a.last_use != b.last_use ? a.last_use > b.last_use : a.path < b.path;
  });
  return entries;
}

void mark_used(const std::string& file) {
  std::error_code ec;  // a read-only cache stays usable: the time is a hint
  fs::last_write_time(file, fs::file_time_type::clock::now(), ec);
}

int trim_cache(const std::string& dir, double limit_bytes, fs::file_time_type run_start) {
  std::vector<CacheEntry> entries = list_cache(dir);
  double total = 0;
  for (const CacheEntry& e : entries) total += static_cast<double>(e.bytes);
  // Some file systems keep whole seconds: a file this run used may look a little older.
  const fs::file_time_type spared = run_start - std::chrono::seconds(2);
  int removed = 0;
  for (auto it = entries.rbegin(); it != entries.rend() && total > limit_bytes; ++it) {
    if (it->last_use >= spared) break;  // the rest are newer still
    std::error_code ec;
    if (fs::remove(it->path, ec)) total -= static_cast<double>(it->bytes), ++removed;
  }
  return removed;
}

int clear_cache(const std::string& dir) {
  int removed = 0;
  std::error_code ec;
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    const bool temporary = name.find(".bin.tmp-") != std::string::npos;
    std::error_code e;
    if ((stage_of(name).empty() && !temporary) || !it->is_regular_file(e)) continue;
    if (fs::remove(it->path(), e)) ++removed;
  }
  return removed;
}

}  // namespace tl
