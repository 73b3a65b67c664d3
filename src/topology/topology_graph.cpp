#include "topology/topology_graph.h"

#include <tbb/parallel_for.h>

#include "field/bin_grid.h"
#include "field/geometry2.h"
#include "field/mesh_metrics.h"

#include <algorithm>
#include <cmath>

namespace tl {

TensorlineParams derive_tensorline_params(const TensorField2& field, TensorlineParams p) {
  const TriMesh2& mesh = field.mesh;
  const double h = mean_edge_length(mesh);
  double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
  for (const Vec2& q : mesh.points)
    xmin = std::min(xmin, q.x), xmax = std::max(xmax, q.x), ymin = std::min(ymin, q.y),
    ymax = std::max(ymax, q.y);
  const double diagonal = std::hypot(xmax - xmin, ymax - ymin);
  if (p.tolerance <= 0) p.tolerance = 1e-3 * h;
  if (p.initial_step <= 0) p.initial_step = 0.5 * h;
  if (p.max_step <= 0) p.max_step = 2 * h;
  if (p.min_step <= 0) p.min_step = 1e-7 * h;
  if (p.snap_radius <= 0) p.snap_radius = 1.5 * h;
  if (p.closing_radius <= 0) p.closing_radius = 0.25 * h;
  if (p.max_length <= 0) p.max_length = 20 * diagonal;
  return p;
}

namespace {

// The same separatrix traced from both of its end points.
bool duplicates(const Separatrix& a, const Separatrix& b, double tol) {
  if (a.line.field != b.line.field || a.line.stop != StopReason::kDegeneratePoint ||
      b.line.stop != StopReason::kDegeneratePoint)
    return false;
  if (!(a.from == b.line.degenerate_point && b.from == a.line.degenerate_point)) return false;
  if (std::abs(a.line.length - b.line.length) > 0.05 * std::max(a.line.length, b.line.length))
    return false;
  // Both ways, so that the relation is symmetric (which of two is dropped is decided apart).
  for (const auto& [x, y] : {std::pair{&a, &b}, std::pair{&b, &a}})
    for (std::size_t i = 0; i < y->line.points.size();
         i += std::max<std::size_t>(1, y->line.points.size() / 16))
      if (distance_to_polyline(y->line.points[i], x->line.points) > tol) return false;
  return true;
}

// Of separatrices traced from both ends, which to keep: of every set of duplicates the
// shortest (the order of the tracing decides only between lines of one length), so that the
// choice does not depend on which end point was numbered first — a field mirrored gets the
// mirrored graph (issue 33: the two-point load's left wedge pair kept its straight joining
// line, the right pair the two curves from its inner wedge, for one and the same structure).
std::vector<bool> duplicate_mask(const std::vector<Separatrix>& traced, double tol) {
  std::vector<bool> dropped(traced.size(), false);
  for (std::size_t j = 0; j < traced.size(); ++j)
    for (std::size_t k = 0; k < traced.size() && !dropped[j]; ++k) {
      if (k == j) continue;
      const double lj = traced[j].line.length, lk = traced[k].line.length;
      if ((lk < lj || (lk == lj && k < j)) && duplicates(traced[k], traced[j], tol))
        dropped[j] = true;
    }
  return dropped;
}

// Segments of accepted lines in a uniform grid, for "is any segment within d of p" queries.
class SegmentGrid {
 public:
  SegmentGrid(double cell, Vec2 lo, Vec2 hi)
      : grid_(BinGrid::with_bin_size(lo, hi, cell)), bins_(grid_.size()) {}
  void add(const std::vector<Vec2>* line, int tag) {
    for (std::size_t i = 0; i + 1 < line->size(); ++i) add_segment(line, i, tag);
  }
  void add_segment(const std::vector<Vec2>* line, std::size_t i, int tag) {
    const Vec2 a = (*line)[i], b = (*line)[i + 1];
    grid_.for_each_bin({std::min(a.x, b.x), std::min(a.y, b.y)},
                       {std::max(a.x, b.x), std::max(a.y, b.y)}, [&](std::size_t bin) {
                         bins_[bin].push_back({line, i, tag});
                       });
  }
  // The closest point within d on a segment with the given tag, if any.
  bool near(Vec2 p, double d, int tag, Vec2& closest) const {
    double best = d;
    bool found = false;
    grid_.for_each_bin({p.x - d, p.y - d}, {p.x + d, p.y + d}, [&](std::size_t bin) {
      for (const Item& it : bins_[bin]) {
        if (it.tag != tag) continue;
        const Vec2 q = closest_point_on_segment(p, (*it.line)[it.index], (*it.line)[it.index + 1]);
        const double dist = length(p - q);
        if (dist <= best) best = dist, closest = q, found = true;
      }
    });
    return found;
  }

 private:
  struct Item {
    const std::vector<Vec2>* line;
    std::size_t index;
    int tag;
  };
  BinGrid grid_;
  std::vector<std::vector<Item>> bins_;
};

}  // namespace

// Cuts each separatrix where it first comes within the join distance of an earlier one of the
// same field (away from degenerate points), and ends it just across that line.
void join_converging(TopologyGraph& g, const TensorField2& field, const TopologyParams& params) {
  const double h = mean_edge_length(field.mesh);
  const double d = params.join_distance > 0 ? params.join_distance : 0.1 * h;
  const Box2 box = bounding_box(field.mesh.points);
  SegmentGrid grid(std::max(4 * d, 2 * h), box.lo, box.hi);
  const double keep_out = 2 * g.tensorline.snap_radius;
  const auto near_degenerate = [&](Vec2 p) {
    for (const DegeneratePoint& q : g.degenerate.points)
      if (length(q.position - p) < keep_out) return true;
    return false;
  };
  // A line that comes back along itself (wrapping round a closed orbit that does not pass
  // through its seed, e.g. a circle of isotropy) is closed where it first meets itself.
  const double loop_min = 4 * h;
  for (std::size_t li = 0; li < g.separatrices.size(); ++li) {
    Separatrix& s = g.separatrices[li];
    auto& pts = s.line.points;
    const int tag = static_cast<int>(s.line.field), own = 2 + static_cast<int>(li);
    std::vector<double> arc(pts.size(), 0.0);
    for (std::size_t i = 1; i < pts.size(); ++i) arc[i] = arc[i - 1] + length(pts[i] - pts[i - 1]);
    std::size_t own_added = 0;
    for (std::size_t i = 1; i < pts.size(); ++i) {
      while (own_added + 1 < i && arc[i] - arc[own_added + 1] > loop_min)
        grid.add_segment(&pts, own_added++, own);
      if (near_degenerate(pts[i])) continue;
      Vec2 q;
      const bool other_line = grid.near(pts[i], d, tag, q);
      if (!other_line && !grid.near(pts[i], d, own, q)) continue;
      // End just across the other line: the exact arrangement makes the junction.
      const Vec2 step = q - pts[i];
      const double len = length(step);
      const Vec2 heading = len > 0 ? (1.0 / len) * step : pts[i] - pts[i - 1];
      const double hl = length(heading);
      pts.resize(i + 1);
      pts.push_back(q + (hl > 0 ? 1e-6 * h / hl : 0.0) * heading);
      s.line.stop = other_line ? StopReason::kJoinedLine : StopReason::kClosedOrbit;
      s.line.degenerate_point = -1;
      ++g.joined;
      break;
    }
    grid.add(&pts, tag);
  }
}

TopologyGraph compute_topology(const TensorField2& field, const MeshTensorSource& source,
                               const TopologyParams& params) {
  TopologyGraph g;
  g.degenerate = find_degenerate_points(field, params.degenerate);
  merge_degenerate_clusters(source, g.degenerate, params.clusters, mean_edge_length(field.mesh),
                            params.degenerate);
  g.boundary = boundary_loops(field.mesh);
  g.tensorline = derive_tensorline_params(field, params.tensorline);

  struct Job {
    int point, ray;
  };
  std::vector<Job> jobs;
  for (std::size_t i = 0; i < g.degenerate.points.size(); ++i) {
    const DegeneratePoint& p = g.degenerate.points[i];
    if (p.type == DegenerateType::kUnstable) continue;
    for (std::size_t r = 0; r < p.rays.size(); ++r)
      if (p.rays[r].separatrix || p.rays[r].spoke || params.trace_parabolic_rays)
        jobs.push_back({static_cast<int>(i), static_cast<int>(r)});
  }
  const TensorlineTracer tracer(source, g.degenerate.points, g.tensorline);
  std::vector<Separatrix> traced(jobs.size());
  // Each separatrix is written by exactly one task: the result does not depend on threads.
  tbb::parallel_for(std::size_t{0}, jobs.size(), [&](std::size_t j) {
    const DegeneratePoint& p = g.degenerate.points[jobs[j].point];
    const DegenerateRay& ray = p.rays[jobs[j].ray];
    const Vec2 dir{std::cos(ray.angle), std::sin(ray.angle)};
    // From outside the structure (a merged cluster's loop), else 1.5 snap radii out.
    const Vec2 seed = p.position + std::max(1.5 * g.tensorline.snap_radius, p.radius) * dir;
    Separatrix s;
    s.from = jobs[j].point;
    s.ray = jobs[j].ray;
    if (source.sample(seed)) {
      s.line = tracer.trace(seed, dir, ray.field, jobs[j].point);
    } else {
      // The seed is outside: the ray reaches the boundary first. Clip it there (bisection on
      // the inside test), the straight ray being all there is of this separatrix.
      double lo = 0, hi = 1;
      for (int k = 0; k < 60; ++k) {
        const double mid = 0.5 * (lo + hi);
        (source.sample(p.position + mid * (seed - p.position)) ? lo : hi) = mid;
      }
      s.line.field = ray.field;
      s.line.stop = StopReason::kBoundary;
      s.line.points = {p.position + lo * (seed - p.position)};
    }
    if (s.line.stop == StopReason::kOffField && s.line.points.size() == 1) {
      // The field at the seed disagrees with the ray: there is no separatrix to draw.
      s.line.points = {p.position};
      s.line.length = 0;
    } else {
      s.line.length += length(s.line.points.front() - p.position);
      s.line.points.insert(s.line.points.begin(), p.position);
    }
    traced[j] = std::move(s);
  });
  const std::vector<bool> dropped = duplicate_mask(traced, 10 * g.tensorline.snap_radius);
  for (std::size_t j = 0; j < traced.size(); ++j) {
    if (dropped[j])
      ++g.duplicates_dropped;
    else
      g.separatrices.push_back(std::move(traced[j]));
  }
  join_converging(g, field, params);
  return g;
}

}  // namespace tl
