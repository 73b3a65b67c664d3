#include "field/local_origin.h"

#include <cmath>

#include "field/geometry2.h"

namespace tl {
namespace {

// The centre's coordinate rounded to a multiple of `step` (a power of two).
double rounded(double centre, double step) {
  return std::round(centre / step) * step;
}

}  // namespace

Vec2 local_origin(const TriMesh2& mesh) {
  if (mesh.points.empty()) return {0, 0};
  const Box2 box = bounding_box(mesh.points);
  const double extent = box.longer_side();
  if (!(extent > 0) || !std::isfinite(extent)) return {0, 0};
  const Vec2 centre = 0.5 * (box.lo + box.hi);
  // Within 16 extents of the origin a float resolves a millionth of the domain: left as is.
  if (std::max(std::abs(centre.x), std::abs(centre.y)) <= 16 * extent) return {0, 0};
  const double step = std::exp2(std::ceil(std::log2(extent)));
  return {rounded(centre.x, step), rounded(centre.y, step)};
}

void translate_points(TriMesh2& mesh, Vec2 by) {
  for (Vec2& p : mesh.points) p = p + by;
}

std::array<double, 16> from_field_coordinates(const std::array<double, 16>& local, Vec2 c) {
  std::array<double, 16> m = local;
  for (std::size_t r = 0; r < 4; ++r) m[4 * r + 3] -= local[4 * r] * c.x + local[4 * r + 1] * c.y;
  return m;
}

}  // namespace tl
