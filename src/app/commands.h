// commands.h — each subcommand registers itself on the application; its callback does the work.
#pragma once

#include <CLI/CLI.hpp>

#include "pipeline/provenance.h"

namespace tl {

void register_field_command(CLI::App& app);
void register_info_command(CLI::App& app);
void register_segment_command(CLI::App& app);
void register_render_command(CLI::App& app);
void register_farm_commands(CLI::App& app);  // farm and assemble
void register_cache_command(CLI::App& app);
void register_compare_command(CLI::App& app);
void register_test_command(CLI::App& app);

// Thrown by a command whose outcome is an exit status other than 0 without an error (compare:
// 1 for "different"); main returns it.
struct CommandExit {
  int status = 0;
  explicit CommandExit(int s) : status(s) {}
};

}  // namespace tl
