// field_summary.h — the numbers `tensorloom info` prints about a field.
#pragma once

#include <cstddef>

#include "field/tensor_field.h"

namespace tl {

struct Range {
  double min = 0, max = 0;
};

struct FieldSummary {
  std::size_t vertices = 0, triangles = 0;
  Range x, y;                          // bounds in the field's 2D coordinates
  double area = 0;                     // domain area
  Range lambda1, lambda2;              // eigenvalue ranges over the vertices
  Range tau_r;                         // relative shear (Eq. 1) with the given A
  std::size_t isotropic_vertices = 0;  // vertices with λ1 == λ2 exactly
};

FieldSummary summarize(const TensorField2& field, double relative_shear_constant = 1.0);

}  // namespace tl
