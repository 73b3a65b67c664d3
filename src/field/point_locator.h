// point_locator.h — which triangle holds a point, in O(1) expected time.
//
// A uniform grid of bins over the bounding box, about one bin per triangle; each triangle is
// listed in every bin its bounding box overlaps (compressed rows: one offsets array, one
// index array). A query tests the few triangles of its bin with barycentric coordinates.
// Points on a shared edge are inside both triangles; the lowest-numbered one is returned,
// so the answer is deterministic.
//
//   PointLocator locator(field.mesh);
//   if (auto hit = locator.locate({0.1, 0.2})) use(hit->triangle, hit->bary);
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "field/bin_grid.h"
#include "field/tensor_field.h"

namespace tl {

struct PointLocation {
  uint32_t triangle = 0;
  std::array<double, 3> bary{};  // weights of the triangle's three vertices, sum 1
};

class PointLocator {
 public:
  explicit PointLocator(const TriMesh2& mesh);

  // The mesh it was built on has been moved into `moved` (its vectors moved with it, so the
  // same points and triangles at the same addresses): the locator follows it. The pipeline
  // builds the locator beside the segmentation and then moves the field into its final place.
  void follow_move(const TriMesh2& moved);

  // The triangle holding p, or nothing when p is outside the domain (beyond a relative
  // tolerance of 1e-12 of the triangle's size, so points on the boundary are inside).
  std::optional<PointLocation> locate(Vec2 p) const;

  // The same answer, tried first in triangle `hint` and a few steps from it across the mesh's
  // edges (then set to the answer): coherent queries, such as the samples of one lane of a
  // packet of pixels, fall in or near the triangle of the last one.
  // The hint is taken only when p lies inside it by a margin (1e-6 of its size) far beyond the
  // tolerance of locate(), where no other triangle of a valid mesh can hold p: so the result,
  // barycentric coordinates included, is bit for bit what locate(p) returns, whatever the hint.
  // Inline, the hint's test and all: out of line, p went through the stack as two 8-byte
  // stores read back as one 16-byte load, a stall that was a third of this call's time.
  std::optional<PointLocation> locate(Vec2 p, uint32_t& hint) const {
    std::array<double, 3> w{};
    if (holds_by_margin(hint, p, w)) return PointLocation{hint, w};
    return locate_near(p, hint, w);
  }

  // Whether weights `w` of a point lie inside their triangle by the hint's margin (1e-6 of its
  // size), far beyond locate()'s tolerance: no other triangle of a valid mesh can hold it.
  static bool inside_by_margin(const std::array<double, 3>& w) {
    constexpr double kMargin = 1e-6;
    return w[0] > kMargin && w[1] > kMargin && w[2] > kMargin;
  }

  // locate(p, hint)'s short walk from triangle `from`, where p has weights `w`: across the edge
  // p lies farthest beyond, at most four steps, `weights_in(t)` giving p's weights in t (the
  // renderer walks on its own records' weights, render/field_records.h). The triangle reached
  // that holds p by the margin (`w` then p's weights in it), or UINT32_MAX.
  template <typename WeightsIn>
  uint32_t walk(uint32_t from, std::array<double, 3>& w, const WeightsIn& weights_in) const {
    for (int step = 0; step < 4 && from < across_.size(); ++step) {
      const int k = w[0] <= w[1] && w[0] <= w[2] ? 0 : w[1] <= w[2] ? 1 : 2;
      from = across(from, k);
      if (from >= across_.size()) break;
      w = weights_in(from);
      if (inside_by_margin(w)) return from;
    }
    return UINT32_MAX;
  }

  // The triangle sharing the edge of t opposite its vertex k (0, 1, 2), or UINT32_MAX on the
  // mesh's boundary: the steps of locate(p, hint)'s walk.
  uint32_t across(uint32_t t, int k) const { return across_[t][static_cast<std::size_t>(k)]; }

 private:
  // The barycentric weights of p in triangle t (both queries use this one arithmetic).
  std::array<double, 3> weights(uint32_t t, Vec2 p) const {
    const auto& tri = mesh_->triangles[t];
    const Vec2 a = mesh_->points[tri[0]], b = mesh_->points[tri[1]], c = mesh_->points[tri[2]];
    const double area2 = cross(b - a, c - a);
    const double w0 = cross(b - p, c - p) / area2;
    const double w1 = cross(c - p, a - p) / area2;
    return {w0, w1, 1.0 - w0 - w1};
  }
  // Whether p lies in triangle t by the hint margin; `w` gets its weights.
  bool holds_by_margin(uint32_t t, Vec2 p, std::array<double, 3>& w) const {
    if (t >= mesh_->triangles.size()) return false;
    w = weights(t, p);  // as locate() computes them
    return inside_by_margin(w);
  }
  // locate(p, hint) where the hint failed (`w`: p's weights in it): the walk, then the bins.
  std::optional<PointLocation> locate_near(Vec2 p, uint32_t& hint, std::array<double, 3> w) const;

  const TriMesh2* mesh_;
  BinGrid grid_;
  std::vector<uint32_t> bin_start_;  // nx*ny + 1 offsets into bin_items_
  std::vector<uint32_t> bin_items_;  // triangle indices
  // across_[t][k]: the triangle sharing the edge of t opposite its vertex k (UINT32_MAX: none).
  std::vector<std::array<uint32_t, 3>> across_;
};

// The field's tensor at a location found by the locator (its triangle's vertices weighted by
// the barycentric coordinates).
SymTensor2 interpolate_at(const TensorField2& field, const PointLocation& at);

// The field's tensor at p, linearly interpolated; nothing outside the domain.
std::optional<SymTensor2> interpolate(const TensorField2& field, const PointLocator& locator,
                                      Vec2 p);

}  // namespace tl
