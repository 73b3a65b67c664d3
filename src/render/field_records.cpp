#include "render/field_records.h"

#include <limits>

namespace tl {

// Triangle a, b, c: p − a = w1·(b − a) + w2·(c − a), so w1 = cross(p − a, c − a) / det and
// w2 = cross(b − a, p − a) / det with det = cross(b − a, c − a); their gradients are constant.
FieldRecord field_record(const TensorField2& field, uint32_t t) {
  const auto& tri = field.mesh.triangles[t];
  const Vec2 a = field.mesh.points[tri[0]], b = field.mesh.points[tri[1]],
             c = field.mesh.points[tri[2]];
  const Vec2 e1 = b - a, e2 = c - a;
  const double det = cross(e1, e2);
  FieldRecord r;
  r.origin = a;
  if (det != 0) {
    r.grad_w1 = {e2.y / det, -e2.x / det};
    r.grad_w2 = {-e1.y / det, e1.x / det};
  } else {  // never inside: no weight compares greater than a margin
    const double nan = std::numeric_limits<double>::quiet_NaN();
    r.grad_w1 = r.grad_w2 = {nan, nan};
  }
  for (std::size_t k = 0; k < 3; ++k) r.tensor[k] = field.tensors[tri[k]];
  return r;
}

}  // namespace tl
