// cache_folder.h — the stage cache as a folder of files a user can see, size and trim.
//
// The cache holds segmentation-KEY.bin, cells-KEY.bin and phase-KEY.bin (stage_cache.h).
// Every read of a file marks it used (its modification time set to now), so the files' times
// are their last use, and after a run the folder is trimmed to its limit (output.cache_limit_mb,
// 500 MB by default) by removing the least recently used files first — never one the run
// itself used. `tensorloom cache list|size|clear` shows and empties it.
//
//   trim_cache(dir, 500e6, run_start);   // the oldest files beyond 500 MB go
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace tl {

struct CacheEntry {
  std::string path;
  std::string stage;  // "segmentation", "cells" or "phase"
  std::uintmax_t bytes = 0;
  std::filesystem::file_time_type last_use;
};

// The cache files in `dir`, most recently used first (none when it does not exist).
std::vector<CacheEntry> list_cache(const std::string& dir);

// Sets the file's modification time to now: it was used (a cache hit).
void mark_used(const std::string& file);

// Removes the least recently used files until the folder holds at most `limit_bytes`, sparing
// those used since `run_start` (the run's own). Returns how many it removed.
int trim_cache(const std::string& dir, double limit_bytes,
               std::filesystem::file_time_type run_start);

// Removes every cache file (and leftover temporaries) in `dir`; returns how many.
int clear_cache(const std::string& dir);

}  // namespace tl
