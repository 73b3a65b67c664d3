// field_records.h — what a plane sample needs of the field triangle it falls in, as one record:
// the triangle's affine map (its first corner and the gradients of the barycentric weights of
// the other two) and the tensors at its three corners.
//
// A sample's gather (renderer.cpp) reads its lane's record, 128 bytes, where it read the
// triangle's three vertex numbers, three points and three tensors and computed two cross
// products and two divisions for the weights, and per stripe phase four corners and two more
// divisions for the phase gradient (stripe_phase.h's sample_phase with gradients: a weight's
// gradient times the subdivision is the sub-triangle's). Each lane of a tile keeps the record of
// the triangle its last sample fell in (a lane's samples lie within one pixel), so a record is
// made when a lane enters a triangle, not per sample, and never for triangles no sample meets:
// one record per field triangle built before the render cost a 64² preview of the default
// scene's 513² field 17–95 ms in page faults for its 63 MB.
//
//   FieldRecord record;
//   uint32_t hint = UINT32_MAX;  // no record yet
//   if (auto at = locate(field, locator, p, hint, record)) tensor = tensor_at(record, at->bary);
#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include "field/point_locator.h"
#include "field/tensor_field.h"

namespace tl {

struct alignas(64) FieldRecord {
  Vec2 origin;            // corner 0
  Vec2 grad_w1, grad_w2;  // ∇ of the weights of corners 1 and 2 (NaN for a degenerate triangle)
  std::array<SymTensor2, 3> tensor;
};
static_assert(sizeof(FieldRecord) == 128, "a record is two cache lines");

// The record of triangle t of `field` (a pure function of the triangle).
FieldRecord field_record(const TensorField2& field, uint32_t t);

// The barycentric weights of p in the record's triangle, from its affine map (no division).
inline std::array<double, 3> weights(const FieldRecord& r, Vec2 p) {
  const Vec2 d = p - r.origin;
  const double w1 = dot(r.grad_w1, d), w2 = dot(r.grad_w2, d);
  return {1.0 - w1 - w2, w1, w2};
}

// The tensor at weights w of the record's triangle (its corners' tensors weighted, as
// interpolate_at).
inline SymTensor2 tensor_at(const FieldRecord& r, const std::array<double, 3>& w) {
  return w[0] * r.tensor[0] + w[1] * r.tensor[1] + w[2] * r.tensor[2];
}

// The triangle holding p (the locator's answer: the same triangle whatever the hint) and p's
// weights in it by weights() above, so the location is a pure function of p. `hint` and
// `record` (the hint's record; unread while the hint is UINT32_MAX) are tried first and set to
// the answer's. As PointLocator::locate's, the hint is taken only where p lies inside it by
// the locator's margin; else the locator's walk on these weights, then its bins.
inline std::optional<PointLocation> locate(const TensorField2& field, const PointLocator& locator,
                                           Vec2 p, uint32_t& hint, FieldRecord& record) {
  if (hint < field.mesh.triangles.size()) {
    std::array<double, 3> w = weights(record, p);
    if (PointLocator::inside_by_margin(w)) return PointLocation{hint, w};
    FieldRecord next;
    const uint32_t reached = locator.walk(hint, w, [&](uint32_t t) {
      next = field_record(field, t);
      return weights(next, p);
    });
    if (reached != UINT32_MAX) {
      hint = reached, record = next;
      return PointLocation{hint, w};
    }
  }
  const std::optional<PointLocation> at = locator.locate(p);
  if (!at) return std::nullopt;
  hint = at->triangle, record = field_record(field, at->triangle);
  return PointLocation{at->triangle, weights(record, p)};
}

}  // namespace tl
