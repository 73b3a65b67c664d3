#include "field/point_locator.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/check.h"

namespace tl {

PointLocator::PointLocator(const TriMesh2& mesh) : mesh_(&mesh) {
  double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin, ymin = xmin, ymax = -xmin;
  for (const Vec2& p : mesh.points) {
    xmin = std::min(xmin, p.x), xmax = std::max(xmax, p.x);
    ymin = std::min(ymin, p.y), ymax = std::max(ymax, p.y);
  }
  if (mesh.points.empty()) return;
  const double w = std::max(xmax - xmin, 1e-300), h = std::max(ymax - ymin, 1e-300);
  // About one bin per triangle, bins roughly square.
  const double bins = std::max<double>(1.0, static_cast<double>(mesh.triangles.size()));
  const int nx = std::clamp(static_cast<int>(std::ceil(std::sqrt(bins * w / h))), 1, 4096);
  const int ny = std::clamp(static_cast<int>(std::ceil(bins / nx)), 1, 4096);
  grid_ = BinGrid({xmin, ymin}, w, h, nx, ny);

  // Two passes: count, then fill.
  std::vector<uint32_t> count(grid_.size() + 1, 0);
  auto for_each_bin = [&](const std::array<uint32_t, 3>& tri, auto&& visit) {
    const Vec2 a = mesh.points[tri[0]], b = mesh.points[tri[1]], c = mesh.points[tri[2]];
    grid_.for_each_bin({std::min({a.x, b.x, c.x}), std::min({a.y, b.y, c.y})},
                       {std::max({a.x, b.x, c.x}), std::max({a.y, b.y, c.y})}, visit);
  };
  for (const auto& tri : mesh.triangles)
    for_each_bin(tri, [&](std::size_t bin) { ++count[bin + 1]; });
  for (std::size_t i = 1; i < count.size(); ++i) count[i] += count[i - 1];
  bin_start_ = count;
  bin_items_.resize(bin_start_.back());
  for (uint32_t t = 0; t < mesh.triangles.size(); ++t)
    for_each_bin(mesh.triangles[t], [&](std::size_t bin) { bin_items_[count[bin]++] = t; });

  // Edge neighbours, through each vertex's triangles (compressed rows, filled in triangle
  // order): the triangle across edge (a, b) of t is the other one of a's that also holds b.
  // The same table as a sort of all 3·T (edge, corner) pairs gave, in a third of the time
  // (0.18 → 0.06 s for the 524 288 triangles of a 513² grid). It only steers locate_near's
  // walk, whose answers are checked, so no result depends on it.
  std::vector<uint32_t> first(mesh.points.size() + 1, 0);
  for (const auto& tri : mesh.triangles)
    for (uint32_t v : tri) ++first[v + 1];
  for (std::size_t i = 1; i < first.size(); ++i) first[i] += first[i - 1];
  std::vector<uint32_t> around(first.back());
  {
    std::vector<uint32_t> next(first.begin(), first.end() - 1);
    for (uint32_t t = 0; t < mesh.triangles.size(); ++t)
      for (uint32_t v : mesh.triangles[t]) around[next[v]++] = t;
  }
  across_.assign(mesh.triangles.size(), {UINT32_MAX, UINT32_MAX, UINT32_MAX});
  for (uint32_t t = 0; t < mesh.triangles.size(); ++t)
    for (uint32_t k = 0; k < 3; ++k) {
      if (across_[t][k] != UINT32_MAX) continue;
      const uint32_t a = mesh.triangles[t][(k + 1) % 3], b = mesh.triangles[t][(k + 2) % 3];
      for (uint32_t i = first[a]; i < first[a + 1]; ++i) {
        const uint32_t u = around[i];
        const auto& other = mesh.triangles[u];
        if (u == t || (other[0] != b && other[1] != b && other[2] != b)) continue;
        // u's corner opposite the shared edge: the one that is neither a nor b.
        const uint32_t j = other[0] != a && other[0] != b   ? 0
                           : other[1] != a && other[1] != b ? 1
                                                            : 2;
        across_[t][k] = u;
        across_[u][j] = t;
        break;
      }
    }
}

void PointLocator::follow_move(const TriMesh2& moved) {
  TL_CHECK(moved.points.empty() || moved.triangles.size() == across_.size(),
           "a locator follows the mesh it was built on");
  mesh_ = &moved;
}

std::optional<PointLocation> PointLocator::locate(Vec2 p) const {
  if (bin_start_.empty() || !std::isfinite(p.x) || !std::isfinite(p.y)) return std::nullopt;
  const Vec2 f = grid_.grid_coordinates(p);
  // Allow points a hair outside the box (on the boundary up to rounding).
  if (f.x < -1e-9 || f.y < -1e-9 || f.x > grid_.nx() * (1 + 1e-9) || f.y > grid_.ny() * (1 + 1e-9))
    return std::nullopt;
  const std::size_t bin = grid_.bin_of(p);
  for (uint32_t k = bin_start_[bin]; k < bin_start_[bin + 1]; ++k) {
    const uint32_t t = bin_items_[k];
    const std::array<double, 3> w = weights(t, p);
    constexpr double kTol = -1e-12;
    if (w[0] >= kTol && w[1] >= kTol && w[2] >= kTol) return PointLocation{t, w};
  }
  return std::nullopt;
}

std::optional<PointLocation> PointLocator::locate_near(Vec2 p, uint32_t& hint,
                                                       std::array<double, 3> w) const {
  // A short walk: step across the edge p lies farthest beyond, a few times (a packet's first
  // sample is a pixel from the one gathered before it, a few field triangles at most).
  if (const uint32_t reached = walk(hint, w, [&](uint32_t t) { return weights(t, p); });
      reached != UINT32_MAX) {
    hint = reached;
    return PointLocation{hint, w};
  }
  std::optional<PointLocation> at = locate(p);
  if (at) hint = at->triangle;
  return at;
}

SymTensor2 interpolate_at(const TensorField2& field, const PointLocation& at) {
  const auto& tri = field.mesh.triangles[at.triangle];
  return at.bary[0] * field.tensors[tri[0]] + at.bary[1] * field.tensors[tri[1]] +
         at.bary[2] * field.tensors[tri[2]];
}

std::optional<SymTensor2> interpolate(const TensorField2& field, const PointLocator& locator,
                                      Vec2 p) {
  const auto hit = locator.locate(p);
  if (!hit) return std::nullopt;
  return interpolate_at(field, *hit);
}

}  // namespace tl
