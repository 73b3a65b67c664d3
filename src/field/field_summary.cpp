#include "field/field_summary.h"

#include <algorithm>
#include <limits>

#include "field/eigen2.h"
#include "field/invariants.h"

namespace tl {
namespace {

void extend(Range& r, double v, bool first) {
  if (first) r = {v, v};
  r.min = std::min(r.min, v), r.max = std::max(r.max, v);
}

}  // namespace

FieldSummary summarize(const TensorField2& field, double A) {
  FieldSummary s;
  s.vertices = field.mesh.points.size();
  s.triangles = field.mesh.triangles.size();
  for (std::size_t i = 0; i < s.vertices; ++i) {
    const bool first = i == 0;
    extend(s.x, field.mesh.points[i].x, first);
    extend(s.y, field.mesh.points[i].y, first);
    const Eigen2 e = eigen_decompose(field.tensors[i]);
    extend(s.lambda1, e.lambda1, first);
    extend(s.lambda2, e.lambda2, first);
    extend(s.tau_r, compute_invariants(e, A).tau_r, first);
    s.isotropic_vertices += e.isotropic;
  }
  for (const auto& t : field.mesh.triangles) {
    const Vec2 a = field.mesh.points[t[0]], b = field.mesh.points[t[1]],
               c = field.mesh.points[t[2]];
    s.area += 0.5 * cross(b - a, c - a);
  }
  return s;
}

}  // namespace tl
