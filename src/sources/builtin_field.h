// builtin_field.h — the description of a built-in field (a load case of the cube [-1,1]^3 cut by
// a plane, sampled on a grid; or the cantilever beam of cantilever.h, which ignores the plane),
// shared by the command line (`tensorloom field`, `segment`) and scene files (`"field": {"builtin":
// {...}}`).
#pragma once

#include <string>
#include <vector>

#include "field/tensor_field.h"

namespace tl {

struct BuiltinField {
  std::string load = "two-point";                      // one-point | two-point | cantilever
  std::string plane = "z=0.5";                         // x=c | y=c | z=c
  std::vector<double> plane_origin, plane_u, plane_v;  // a general rectangle (all three)
  std::string resolution = "257";    // N or NxM vertices (cantilever: N along, as many across
                                     // as keep the grid square)
  double magnitude = 1.0;            // P
  double poisson = 0.3;              // nu
  double half_separation = 0.5;      // two-point: loads at (-d, 0), (+d, 0)
  std::vector<std::string> load_at;  // "x,y,P" custom loads, replacing `load`
  double min_depth = 1e-3;           // depth clamp near the top face
};

// Builds the field; throws InputError on impossible parameters.
TensorField2 make_builtin_field(const BuiltinField& description);

// How many vertices make_builtin_field will make (for estimates before it runs).
double builtin_vertex_count(const BuiltinField& description);

}  // namespace tl
