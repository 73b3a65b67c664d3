// tensorloom cache — the stage cache folder (pipeline/cache_folder.h) seen and emptied:
//   tensorloom cache list  [--cache-dir DIR]   every file: stage, size, last use, most recent first
//   tensorloom cache size  [--cache-dir DIR]   the files and bytes per stage, and the total
//   tensorloom cache clear [--cache-dir DIR]   removes every cache file (and leftover temporaries)
#include <fmt/core.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <memory>

#include "app/commands.h"
#include "pipeline/cache_folder.h"
#include "segmentation/cache.h"

namespace tl {
namespace {

// How long ago a file was last used, for people ("3 min ago", "2 days ago").
std::string age_text(std::filesystem::file_time_type t) {
  const double s =
      std::chrono::duration<double>(std::filesystem::file_time_type::clock::now() - t).count();
  if (s < 120) return fmt::format("{:.0f} s ago", std::max(s, 0.0));
  if (s < 7200) return fmt::format("{:.0f} min ago", s / 60);
  if (s < 172800) return fmt::format("{:.0f} h ago", s / 3600);
  return fmt::format("{:.0f} days ago", s / 86400);
}

void print_list(const std::string& dir) {
  const std::vector<CacheEntry> entries = list_cache(dir);
  fmt::print("{}: {} files\n", dir, entries.size());
  for (const CacheEntry& e : entries)
    fmt::print("  {:<12} {:>9.1f} MB  {:<14} {}\n", e.stage, static_cast<double>(e.bytes) / 1e6,
               age_text(e.last_use), std::filesystem::path(e.path).filename().string());
}

void print_size(const std::string& dir) {
  std::map<std::string, std::pair<int, double>> per_stage;
  double total = 0;
  for (const CacheEntry& e : list_cache(dir)) {
    auto& [files, bytes] = per_stage[e.stage];
    ++files, bytes += static_cast<double>(e.bytes), total += static_cast<double>(e.bytes);
  }
  for (const auto& [stage, count] : per_stage)
    fmt::print("  {:<12} {:>4} files {:>9.1f} MB\n", stage, count.first, count.second / 1e6);
  fmt::print("{}: {:.1f} MB in all\n", dir, total / 1e6);
}

}  // namespace

void register_cache_command(CLI::App& app) {
  struct State {
    std::string action, cache_dir;
  };
  auto st = std::make_shared<State>();
  CLI::App* cmd = app.add_subcommand(
      "cache",
      "The stage cache: list its files, their size, or clear it (renders trim it to "
      "output.cache_limit_mb, least recently used first)");
  cmd->add_option("action", st->action, "list, size or clear")
      ->required()
      ->check(CLI::IsMember({"list", "size", "clear"}));
  cmd->add_option("--cache-dir", st->cache_dir,
                  "The cache folder (default: " + default_cache_dir() + ")");
  cmd->callback([st] {
    const std::string dir = st->cache_dir.empty() ? default_cache_dir() : st->cache_dir;
    if (st->action == "list") {
      print_list(dir);
    } else if (st->action == "size") {
      print_size(dir);
    } else {
      fmt::print("{}: removed {} files\n", dir, clear_cache(dir));
    }
  });
}

}  // namespace tl
