// color_ranges.h — the "auto" ranges of colour layers, from the field being rendered.
//
// An automatic range is the scalar's minimum and maximum over the field's vertices (the field
// is linear in each triangle, so for λ, τ and the trace these bound the values inside too);
// with a diverging map and a signed scalar (λ1, λ2, det, trace) it is made symmetric about 0,
// even where the field has one sign only, so zero keeps the middle colour.
#pragma once

#include <vector>

#include "field/tensor_field.h"
#include "post/scalar_blur.h"
#include "shading/layer.h"

namespace tl {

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
