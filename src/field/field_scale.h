// field_scale.h — the stress level a field is drawn at: λ_ref, which turns eigenvalues into
// the dimensionless λ̂ = λ / λ_ref that Eq. 2 maps (frequencies, glyph radii), and A of Eq. 1,
// the level below which a tensor counts as isotropic in τ_R.
//
// Why a scale at all: F(λ) = a + σ·tanh(λ) and τ_R = |λ1 − λ2| / √(λ1² + λ2² + A²) are written
// for stresses of order one. The built-in fields reach |λ| ≈ 0.27, where tanh is linear and
// small (F varies by less than an octave, Eq. 5 is invisible) and A = 1 swamps the
// eigenvalues (τ_R ≈ 0.97 τ: not relative at all); a FEM field in MPa reaches thousands,
// where tanh saturates. Dividing by the field's own stress level makes both work in any units.
//
//   λ_ref (automatic): the area-weighted 95th percentile of the spectral magnitude
//          ‖T‖ = max(|λ1|, |λ2|) over the domain. A percentile, not the maximum, because point
//          loads, notches and crack tips make FEM stresses singular: the maximum is set by one
//          element and grows with mesh refinement, the 95th percentile converges. Area-weighted
//          (each vertex carries a third of its triangles' area) so that a mesh graded towards a
//          load does not pull the scale towards it.
//   A (automatic): 0.05 · λ_ref. Tensors well below a twentieth of the field's typical stress
//          count as isotropic; above it τ_R is the scale-free anisotropy |λ1 − λ2| / ‖λ‖.
//
// Either can be given in the field's units instead (scene "field": {"lambda_ref": 250,
// "relative_shear_constant": 5}).
//
// Example: T = diag(2, −2) at every vertex: ‖T‖ = 2 everywhere, λ_ref = 2, A = 0.1,
// λ̂ = ±1, τ_R = 4 / √(8 + 0.01) ≈ 1.413.
#pragma once

#include <optional>
#include <string>

#include "field/tensor_field.h"

namespace tl {

inline constexpr double kFieldScalePercentile = 0.95;
inline constexpr double kRelativeShearFraction = 0.05;

struct FieldScaleParams {
  std::optional<double> lambda_ref;               // none: automatic
  std::optional<double> relative_shear_constant;  // none: automatic
};

struct FieldScale {
  double lambda_ref = 1;
  double relative_shear_constant = 1;  // A of Eq. 1
  bool lambda_ref_auto = false, relative_shear_auto = false;

  bool operator==(const FieldScale&) const = default;
};

// Throws InputError (naming `where`) when a given value is not finite and positive, or when an
// automatic λ_ref is needed and the field is zero everywhere.
FieldScale resolve_field_scale(const TensorField2& field, const FieldScaleParams& params,
                               const char* where = "field");

// The field in its own scale, what the segmentation decides on: every tensor divided by λ_ref
// and rounded to float precision, and Â = A / λ_ref rounded alike (mesh, frame and notes as
// they are). Thresholds on this field are relative: a field and the same field in other units
// (× 10^k) give the same numbers, bit for bit, because the quotients agree to a few double ulps
// and float rounding absorbs that — unless a quotient lies within those ulps of a float rounding
// boundary, odds about 1e-8 per value.
struct ScaledField {
  TensorField2 field;
  double relative_shear_constant = 1;  // Â
};
ScaledField scaled_field(const TensorField2& field, const FieldScale& scale);

// "lambda_ref 1.332 MPa (95th percentile of |lambda|), A 0.06662 MPa (0.05 lambda_ref)": how
// `info` and `render` both print a scale (`unit` may be empty), so the two can be compared.
std::string describe_field_scale(const FieldScale& scale, const std::string& unit);

// The weighted quantiles qs (each in [0, 1]) of `values`: for each q the smallest value whose
// cumulative weight, in increasing order of value (ties by index), reaches q of the total.
// 0 for each when there are no values or no weight. One sort for all of them.
std::vector<double> weighted_quantiles(const std::vector<double>& values,
                                       const std::vector<double>& weights,
                                       const std::vector<double>& qs);
// Lumped vertex areas: a third of each adjacent triangle's area.
std::vector<double> vertex_areas(const TriMesh2& mesh);
// The area-weighted quantile q of per-vertex values.
double area_weighted_quantile(const TriMesh2& mesh, const std::vector<double>& values, double q);

}  // namespace tl
