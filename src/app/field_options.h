// field_options.h — the command-line options that describe a built-in field, shared by every
// subcommand that can take one (`field`, `segment`).
#pragma once

#include <CLI/CLI.hpp>

#include "sources/builtin_field.h"

namespace tl {

void add_field_options(CLI::App& app, BuiltinField& options);

}  // namespace tl
