#include "topology/topology_graph.h"

#include <tbb/parallel_for.h>

#include "field/field_summary.h"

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
  if (p.snap_radius <= 0) p.snap_radius = 0.5 * h;
  if (p.closing_radius <= 0) p.closing_radius = 0.25 * h;
  if (p.max_length <= 0) p.max_length = 20 * diagonal;
  return p;
}

namespace {

double distance_to_polyline(Vec2 q, const std::vector<Vec2>& line) {
  double best = 1e300;
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const Vec2 ab = line[i + 1] - line[i];
    const double len2 = dot(ab, ab);
    const double s = len2 > 0 ? std::clamp(dot(q - line[i], ab) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, length(q - (line[i] + s * ab)));
  }
  return best;
}

// The same separatrix traced from both of its end points.
bool duplicates(const Separatrix& a, const Separatrix& b, double tol) {
  if (a.line.field != b.line.field || a.line.stop != StopReason::kDegeneratePoint ||
      b.line.stop != StopReason::kDegeneratePoint)
    return false;
  if (!(a.from == b.line.degenerate_point && b.from == a.line.degenerate_point)) return false;
  if (std::abs(a.line.length - b.line.length) > 0.05 * std::max(a.line.length, b.line.length))
    return false;
  for (std::size_t i = 0; i < b.line.points.size();
       i += std::max<std::size_t>(1, b.line.points.size() / 16))
    if (distance_to_polyline(b.line.points[i], a.line.points) > tol) return false;
  return true;
}

}  // namespace

TopologyGraph compute_topology(const TensorField2& field, const MeshTensorSource& source,
                               const TopologyParams& params) {
  TopologyGraph g;
  g.degenerate = find_degenerate_points(field, params.degenerate);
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
      if (p.rays[r].separatrix || params.trace_parabolic_rays)
        jobs.push_back({static_cast<int>(i), static_cast<int>(r)});
  }
  const TensorlineTracer tracer(source, g.degenerate.points, g.tensorline);
  std::vector<Separatrix> traced(jobs.size());
  // Each separatrix is written by exactly one task: the result does not depend on threads.
  tbb::parallel_for(std::size_t{0}, jobs.size(), [&](std::size_t j) {
    const DegeneratePoint& p = g.degenerate.points[jobs[j].point];
    const DegenerateRay& ray = p.rays[jobs[j].ray];
    const Vec2 dir{std::cos(ray.angle), std::sin(ray.angle)};
    const Vec2 seed = p.position + (1.5 * g.tensorline.snap_radius) * dir;
    Separatrix s;
    s.from = jobs[j].point;
    s.ray = jobs[j].ray;
    if (source.sample(seed)) {
      s.line = tracer.trace(seed, dir, ray.field, jobs[j].point);
    } else {
      s.line.field = ray.field;
      s.line.stop = StopReason::kBoundary;
      s.line.points = {seed};
    }
    s.line.points.insert(s.line.points.begin(), p.position);
    s.line.length += length(seed - p.position);
    traced[j] = std::move(s);
  });
  const double tol = 10 * g.tensorline.snap_radius;
  for (std::size_t j = 0; j < traced.size(); ++j) {
    bool dup = false;
    for (const Separatrix& kept : g.separatrices)
      if (duplicates(kept, traced[j], tol)) dup = true;
    if (dup)
      ++g.duplicates_dropped;
    else
      g.separatrices.push_back(std::move(traced[j]));
  }
  return g;
}

}  // namespace tl
