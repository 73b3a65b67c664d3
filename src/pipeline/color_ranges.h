// color_ranges.h — the "auto" ranges of colour layers, from the field being rendered.
//
// An automatic range runs from the scalar's area-weighted 1st to its 99th percentile over the
// domain (field_scale.h's quantile): robust where a FEM field is singular at a load or a notch,
// whose few huge values would otherwise squeeze every other colour into the middle of the map
// (values beyond are clamped to the end colours). With a diverging map and a signed scalar
// (λ1, λ2, det, trace) it is made symmetric about 0, even where the field has one sign only, so
// zero keeps the middle colour.
#pragma once

#include <vector>

#include "field/tensor_field.h"
#include "post/scalar_blur.h"
#include "shading/layer.h"

namespace tl {

inline constexpr double kRangeQuantile = 0.01;

struct ScalarRange {
  double lo = 0, hi = 1;
};
ScalarRange scalar_range(Scalar scalar, const TensorField2& field, double relative_shear_constant,
                         bool symmetric);

void resolve_color_range(ScalarColorLayer& color, const TensorField2& field,
                         double relative_shear_constant);
void resolve_color_ranges(std::vector<Layer>& layers, const TensorField2& field,
                          double relative_shear_constant);
void resolve_weight_range(ScalarWeight& weight, const TensorField2& field,
                          double relative_shear_constant);

}  // namespace tl
