#include "field/point_locator.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tl {

PointLocator::PointLocator(const TriMesh2& mesh) : mesh_(mesh) {
  double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin, ymin = xmin, ymax = -xmin;
  for (const Vec2& p : mesh.points) {
    xmin = std::min(xmin, p.x), xmax = std::max(xmax, p.x);
    ymin = std::min(ymin, p.y), ymax = std::max(ymax, p.y);
  }
  if (mesh.points.empty()) return;
  const double w = std::max(xmax - xmin, 1e-300), h = std::max(ymax - ymin, 1e-300);
  // About one bin per triangle, bins roughly square.
  const double bins = std::max<double>(1.0, static_cast<double>(mesh.triangles.size()));
  nx_ = std::clamp(static_cast<int>(std::ceil(std::sqrt(bins * w / h))), 1, 4096);
  ny_ = std::clamp(static_cast<int>(std::ceil(bins / nx_)), 1, 4096);
  x0_ = xmin, y0_ = ymin;
  inv_bin_w_ = nx_ / w, inv_bin_h_ = ny_ / h;

  // Two passes: count, then fill.
  std::vector<uint32_t> count(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
  auto for_each_bin = [&](const std::array<uint32_t, 3>& tri, auto&& visit) {
    const Vec2 a = mesh.points[tri[0]], b = mesh.points[tri[1]], c = mesh.points[tri[2]];
    const int bx0 = bin_x(std::min({a.x, b.x, c.x})), bx1 = bin_x(std::max({a.x, b.x, c.x}));
    const int by0 = bin_y(std::min({a.y, b.y, c.y})), by1 = bin_y(std::max({a.y, b.y, c.y}));
    for (int by = by0; by <= by1; ++by)
      for (int bx = bx0; bx <= bx1; ++bx) visit(static_cast<std::size_t>(by) * nx_ + bx);
  };
  for (const auto& tri : mesh.triangles)
    for_each_bin(tri, [&](std::size_t bin) { ++count[bin + 1]; });
  for (std::size_t i = 1; i < count.size(); ++i) count[i] += count[i - 1];
  bin_start_ = count;
  bin_items_.resize(bin_start_.back());
  for (uint32_t t = 0; t < mesh.triangles.size(); ++t)
    for_each_bin(mesh.triangles[t], [&](std::size_t bin) { bin_items_[count[bin]++] = t; });
}

int PointLocator::bin_x(double x) const {
  return std::clamp(static_cast<int>((x - x0_) * inv_bin_w_), 0, nx_ - 1);
}
int PointLocator::bin_y(double y) const {
  return std::clamp(static_cast<int>((y - y0_) * inv_bin_h_), 0, ny_ - 1);
}

std::optional<PointLocation> PointLocator::locate(Vec2 p) const {
  if (bin_start_.empty() || !std::isfinite(p.x) || !std::isfinite(p.y)) return std::nullopt;
  const double fx = (p.x - x0_) * inv_bin_w_, fy = (p.y - y0_) * inv_bin_h_;
  // Allow points a hair outside the box (on the boundary up to rounding).
  if (fx < -1e-9 || fy < -1e-9 || fx > nx_ * (1 + 1e-9) || fy > ny_ * (1 + 1e-9))
    return std::nullopt;
  const std::size_t bin = static_cast<std::size_t>(bin_y(p.y)) * nx_ + bin_x(p.x);
  for (uint32_t k = bin_start_[bin]; k < bin_start_[bin + 1]; ++k) {
    const uint32_t t = bin_items_[k];
    const auto& tri = mesh_.triangles[t];
    const Vec2 a = mesh_.points[tri[0]], b = mesh_.points[tri[1]], c = mesh_.points[tri[2]];
    const double area2 = cross(b - a, c - a);
    const double w0 = cross(b - p, c - p) / area2;
    const double w1 = cross(c - p, a - p) / area2;
    const double w2 = 1.0 - w0 - w1;
    constexpr double kTol = -1e-12;
    if (w0 >= kTol && w1 >= kTol && w2 >= kTol) return PointLocation{t, {w0, w1, w2}};
  }
  return std::nullopt;
}

std::optional<SymTensor2> interpolate(const TensorField2& field, const PointLocator& locator,
                                      Vec2 p) {
  const auto hit = locator.locate(p);
  if (!hit) return std::nullopt;
  const auto& tri = field.mesh.triangles[hit->triangle];
  return hit->bary[0] * field.tensors[tri[0]] + hit->bary[1] * field.tensors[tri[1]] +
         hit->bary[2] * field.tensors[tri[2]];
}

}  // namespace tl
