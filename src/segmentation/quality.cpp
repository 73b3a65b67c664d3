#include "segmentation/quality.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "field/eigen2.h"
#include "field/field_scale.h"
#include "field/geometry2.h"
#include "field/point_locator.h"

namespace tl {
namespace {

double loop_length(const std::vector<Vec2>& loop) {
  double p = 0;
  for (std::size_t i = 0; i < loop.size(); ++i) p += length(loop[(i + 1) % loop.size()] - loop[i]);
  return p;
}

}  // namespace

double cell_mean_width(const Segmentation& s, const Cell& c) {
  double perimeter = loop_length(cell_polygon(s, c));
  for (const auto& h : c.holes) perimeter += loop_length(chain_loop_polygon(s, h));
  return perimeter > 0 ? 2 * c.area / perimeter : 0;
}

LineAlignment line_alignment(const TensorField2& field, const std::vector<const SegLine*>& lines,
                             const std::vector<CaptureDisc>& near_points) {
  const PointLocator locator(field.mesh);
  LineAlignment a;
  std::vector<double> angles, weights;
  for (const SegLine* l : lines) {
    if (l->origin == LineOrigin::kBoundary) continue;
    ++a.lines;
    for (std::size_t i = 0; i + 1 < l->points.size(); ++i) {
      const Vec2 d = l->points[i + 1] - l->points[i];
      const double len = length(d);
      if (!(len > 0)) continue;
      const Vec2 mid = 0.5 * (l->points[i] + l->points[i + 1]);
      bool near = false;
      for (const CaptureDisc& c : near_points) near |= length(mid - c.centre) <= c.radius;
      if (near) {
        a.length_near_points += len;
        continue;
      }
      const auto t = interpolate(field, locator, mid);
      if (!t) continue;  // a hair outside the domain (lines are pushed across the boundary)
      const Eigen2 e = eigen_decompose(*t);
      if (e.isotropic) continue;
      const Vec2 v = l->field == EigenField::kMajor ? e.major : e.minor;
      const double c = std::min(1.0, std::abs(dot(v, d)) / len);
      angles.push_back(std::acos(c) * 180 / std::numbers::pi);
      weights.push_back(len);
      a.length += len;
    }
  }
  if (angles.empty()) return a;
  const auto q = weighted_quantiles(angles, weights, {0.5, 0.99});
  a.p50_degrees = q[0], a.p99_degrees = q[1];
  double above = 0;
  for (std::size_t i = 0; i < angles.size(); ++i) {
    a.max_degrees = std::max(a.max_degrees, angles[i]);
    if (angles[i] > 2) above += weights[i];
  }
  a.length_above_2_degrees = a.length > 0 ? above / a.length : 0;
  return a;
}

SegmentationQuality measure_segmentation_quality(const TensorField2& field, const Segmentation& s) {
  SegmentationQuality q;
  std::vector<const SegLine*> seps, refs, all;
  for (const SegLine& l : s.lines) {
    if (l.origin == LineOrigin::kBoundary) continue;
    (l.origin == LineOrigin::kSeparatrix ? seps : refs).push_back(&l);
    all.push_back(&l);
    q.longest_line_points = std::max(q.longest_line_points, static_cast<int>(l.points.size()));
  }
  std::vector<CaptureDisc> discs;
  for (const DegeneratePoint& p : s.degenerate.points)
    discs.push_back({p.position, std::max(s.tensorline.snap_radius, p.radius)});
  q.separatrices = line_alignment(field, seps, discs);
  q.refinement = line_alignment(field, refs, discs);
  q.all = line_alignment(field, all, discs);

  CellWidths& w = q.widths;
  w.domain_width = bounding_box(field.mesh.points).longer_side();
  std::vector<double> widths;
  for (const Cell& c : s.cells) {
    const double width = w.domain_width > 0 ? cell_mean_width(s, c) / w.domain_width : 0;
    widths.push_back(width);
    const bool narrow = width < w.narrow_fraction;
    ++w.cells, w.narrow += narrow;
    if (c.degenerate_points.empty()) ++w.free_cells, w.narrow_free += narrow;
  }
  if (!widths.empty()) {
    const auto qs =
        weighted_quantiles(widths, std::vector<double>(widths.size(), 1.0), {0.1, 0.5, 0.9});
    w.p10 = qs[0], w.p50 = qs[1], w.p90 = qs[2];
    w.min = *std::min_element(widths.begin(), widths.end());
  }
  return q;
}

}  // namespace tl
