// color_ranges.h — the "auto" ranges of colour layers, from the field being rendered.
//
// An automatic range runs from the scalar's area-weighted 1st to its 99th percentile over the
// domain (field_scale.h's quantile): robust where a FEM field is singular at a load or a notch,
// whose few huge values would otherwise squeeze every other colour into the middle of the map
// (values beyond are clamped to the end colours). With a diverging map and a signed scalar
// (λ1, λ2, det, trace) it is made symmetric about 0, even where the field has one sign only, so
// zero keeps the middle colour.
//
// One range per quantity in a figure: automatic ranges of colours that show one physical
// quantity — λ1 and λ2 are both principal stresses; any other scalar is its own — are joined
// into their union (symmetric still where it was), so that equal values have equal colours in
// every layer and the glyphs (at the isotropic point of Fig. 6a, where λ1 = λ2, both stripe sets
// have one colour). The legend then draws one bar for them (figure_outputs.cpp).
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

// The quantity a scalar measures, for sharing ranges: λ2 is reported as λ1 (both principal
// stresses); every other scalar is its own.
Scalar quantity_of(Scalar scalar);

void resolve_color_range(ScalarColorLayer& color, const TensorField2& field,
                         double relative_shear_constant);
// Every automatic colour range of the layers and of `glyph_color` (may be null), one range per
// quantity (see above).
void resolve_color_ranges(std::vector<Layer>& layers, ScalarColorLayer* glyph_color,
                          const TensorField2& field, double relative_shear_constant);
void resolve_weight_range(ScalarWeight& weight, const TensorField2& field,
                          double relative_shear_constant);

}  // namespace tl
