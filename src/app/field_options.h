// field_options.h — the command-line description of a built-in field, shared by every
// subcommand that can take one (`field` now; `segment` and `render` later).
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "field/tensor_field.h"

namespace tl {

struct FieldOptions {
  std::string load = "two-point";                      // one-point | two-point
  std::string plane = "z=0.5";                         // x=c | y=c | z=c
  std::vector<double> plane_origin, plane_u, plane_v;  // a general rectangle (all three)
  std::string resolution = "257";                      // N or NxM vertices
  double magnitude = 1.0;                              // P
  double poisson = 0.3;                                // ν
  double half_separation = 0.5;                        // two-point: loads at (∓d, 0)
  std::vector<std::string> load_at;                    // "x,y,P" custom loads, replacing --load
  double min_depth = 1e-3;                             // depth clamp near the top face
};

void add_field_options(CLI::App& app, FieldOptions& options);

// Builds the field; throws InputError on impossible parameters.
TensorField2 make_field(const FieldOptions& options);

}  // namespace tl
