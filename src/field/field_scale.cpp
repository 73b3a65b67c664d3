#include "field/field_scale.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include <fmt/core.h>
#include <tbb/parallel_sort.h>

#include "core/error.h"
#include "field/eigen2.h"

namespace tl {

std::vector<double> weighted_quantiles(const std::vector<double>& values,
                                       const std::vector<double>& weights,
                                       const std::vector<double>& qs) {
  std::vector<double> out(qs.size(), 0.0);
  const double total = std::accumulate(weights.begin(), weights.end(), 0.0);
  if (values.empty() || !(total > 0)) return out;
  // (value, index) pairs sorted directly: the order of an index sort by value with ties by
  // index, so the sums below and the result do not depend on the sort's stability, at half
  // the cost (no indirection into `values` in each comparison). The order is total, so the
  // parallel sort gives the same sequence on any number of threads (20 ms of the default
  // scene's start on one core at 513²).
  struct Ranked {
    double value;
    std::size_t index;
  };
  std::vector<Ranked> order(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) order[i] = {values[i], i};
  tbb::parallel_sort(order.begin(), order.end(), [](const Ranked& a, const Ranked& b) {
    return a.value < b.value || (a.value == b.value && a.index < b.index);
  });
  for (std::size_t k = 0; k < qs.size(); ++k) {
    out[k] = order.back().value;
    double sum = 0;
    for (const Ranked& r : order) {
      sum += weights[r.index];
      if (sum >= qs[k] * total) {
        out[k] = r.value;
        break;
      }
    }
  }
  return out;
}

std::vector<double> vertex_areas(const TriMesh2& mesh) {
  std::vector<double> weight(mesh.points.size(), 0.0);
  for (const auto& t : mesh.triangles) {
    const Vec2 a = mesh.points[t[0]], b = mesh.points[t[1]], c = mesh.points[t[2]];
    const double area = 0.5 * std::abs(cross(b - a, c - a));
    for (uint32_t v : t) weight[v] += area / 3;
  }
  return weight;
}

double area_weighted_quantile(const TriMesh2& mesh, const std::vector<double>& values, double q) {
  return weighted_quantiles(values, vertex_areas(mesh), {q})[0];
}

FieldScale resolve_field_scale(const TensorField2& field, const FieldScaleParams& params,
                               const char* where) {
  const auto check = [&](const std::optional<double>& v, const char* key) {
    if (v && !(std::isfinite(*v) && *v > 0))
      throw InputError("", std::string(where) + "." + key,
                       key + std::string(" must be a positive stress in the field's units; got ") +
                           std::to_string(*v),
                       "give a positive number, or \"auto\" to take it from the field");
  };
  check(params.lambda_ref, "lambda_ref");
  check(params.relative_shear_constant, "relative_shear_constant");

  FieldScale s;
  if (params.lambda_ref) {
    s.lambda_ref = *params.lambda_ref;
  } else {
    std::vector<double> magnitude(field.tensors.size());
    for (std::size_t i = 0; i < field.tensors.size(); ++i) {
      const Eigen2 e = eigen_decompose(field.tensors[i]);
      magnitude[i] = std::max(std::abs(e.lambda1), std::abs(e.lambda2));
    }
    s.lambda_ref = area_weighted_quantile(field.mesh, magnitude, kFieldScalePercentile);
    s.lambda_ref_auto = true;
    if (!(s.lambda_ref > 0) || !std::isfinite(s.lambda_ref))
      throw InputError(field.origin, std::string(where) + ".lambda_ref",
                       "the field's stresses are zero almost everywhere, so it has no stress "
                       "level to draw eigenvalues at",
                       "give \"lambda_ref\" in the field's units");
  }
  if (params.relative_shear_constant) {
    s.relative_shear_constant = *params.relative_shear_constant;
  } else {
    s.relative_shear_constant = kRelativeShearFraction * s.lambda_ref;
    s.relative_shear_auto = true;
  }
  return s;
}

ScaledField scaled_field(const TensorField2& field, const FieldScale& scale) {
  // Through a volatile float: GCC 12.2's SLP vectorizer at -O2 and above drops a plain
  // static_cast<double>(static_cast<float>(v)) for some lanes (seen here: xx and xy of every
  // tensor at -O2, of the loop's remainder at -O3), which would make the rounding a matter of
  // the loop's length; a volatile store cannot be elided.
  const auto rounded = [](double v) {
    volatile float f = static_cast<float>(v);
    return static_cast<double>(f);
  };
  ScaledField out{field, rounded(scale.relative_shear_constant / scale.lambda_ref)};
  for (SymTensor2& t : out.field.tensors)
    t = {rounded(t.xx / scale.lambda_ref), rounded(t.xy / scale.lambda_ref),
         rounded(t.yy / scale.lambda_ref)};
  return out;
}

std::string describe_field_scale(const FieldScale& scale, const std::string& unit) {
  const std::string u = unit.empty() ? "" : " " + unit;
  return fmt::format("lambda_ref {:.4g}{} ({}), A {:.4g}{} ({})", scale.lambda_ref, u,
                     scale.lambda_ref_auto ? "95th percentile of |lambda|" : "given",
                     scale.relative_shear_constant, u,
                     scale.relative_shear_auto ? "0.05 lambda_ref" : "given");
}

}  // namespace tl
