// field_options.h — the command-line options that describe a built-in field, shared by every
// subcommand that can take one (`field`, `segment`), the field's scale, and how a file is read.
#pragma once

#include <CLI/CLI.hpp>

#include "field/field_scale.h"
#include "sources/builtin_field.h"
#include "sources/read_field.h"

namespace tl {

void add_field_options(CLI::App& app, BuiltinField& options);

// --lambda-ref and --relative-shear-constant: the field's scale (field_scale.h) in the field's
// units, as a scene's "field" block gives it; unset, each is automatic. `info`, `segment` and
// `render` resolve it with the one function, so all three use the same λ_ref and A.
void add_field_scale_options(CLI::App& app, FieldScaleParams& scale);

// Refuses options that would be ignored: the built-in field's with a field file, the read
// options without one. `file`: the command's field file, or "" for the built-in field.
void check_field_source_options(const CLI::App& app, const std::string& file);

// --array, --components, --cut and --time: how a field file is read (read_field.h), the same
// keys as a scene's "field" block (array, components, cut, time).
void add_read_options(CLI::App& app, ReadOptions& read);

}  // namespace tl
