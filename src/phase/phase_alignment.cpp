#include "phase/phase_alignment.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "field/eigen2.h"
#include "field/geometry2.h"
#include "field/point_locator.h"

namespace tl {

double phase_misalignment_deg(const TensorField2& field, const StripePhase& phase,
                              uint32_t triangle, const std::array<double, 3>& bary) {
  const Eigen2 e = eigen_decompose(interpolate_at(field, {triangle, bary}));
  const double spread = std::abs(e.lambda1) + std::abs(e.lambda2);
  if (!(spread > 0) || (e.lambda1 - e.lambda2) < 0.05 * spread) return -1;
  const Vec2 g = sample_phase(phase, field.mesh, triangle, bary).gradient;
  const double norm = length(g);
  if (!(norm > 0)) return -1;
  // The iso-line is perpendicular to g: its angle to the followed direction d is the angle
  // between g and the other eigenvector.
  const Vec2 across = phase.field == EigenField::kMajor ? e.minor : e.major;
  const double cosine = std::min(1.0, std::abs(dot(g, across)) / (norm * length(across)));
  return std::acos(cosine) * 180 / std::numbers::pi;
}

AlignmentStats measure_phase_alignment(const TensorField2& field, const StripePhase& phase,
                                       int pixels) {
  AlignmentStats stats;
  if (field.mesh.points.empty() || pixels < 1) return stats;
  const Box2 box = bounding_box(field.mesh.points);
  const Vec2 lo = box.lo, hi = box.hi;
  const PointLocator locator(field.mesh);
  std::vector<double> angles;
  angles.reserve(static_cast<std::size_t>(pixels) * pixels);
  for (int j = 0; j < pixels; ++j)
    for (int i = 0; i < pixels; ++i) {
      const Vec2 p{lo.x + (i + 0.5) / pixels * (hi.x - lo.x),
                   lo.y + (j + 0.5) / pixels * (hi.y - lo.y)};
      const auto at = locator.locate(p);
      if (!at) continue;
      const double a = phase_misalignment_deg(field, phase, at->triangle, at->bary);
      if (a >= 0) angles.push_back(a);
    }
  stats.samples = angles.size();
  if (angles.empty()) return stats;
  stats.within_10deg = static_cast<double>(std::count_if(angles.begin(), angles.end(),
                                                         [](double a) { return a <= 10; })) /
                       static_cast<double>(angles.size());
  std::sort(angles.begin(), angles.end());
  stats.median_deg = angles[angles.size() / 2];
  stats.p95_deg = angles[std::min(angles.size() - 1, angles.size() * 95 / 100)];
  return stats;
}

}  // namespace tl
