#include "shading/topology_layer.h"

#include <algorithm>
#include <cmath>

#include "field/bin_grid.h"
#include "field/geometry2.h"

namespace tl {

enum class MarkKind {
  kMajor,
  kMinor,
  kRefinement,
  kWedge,
  kTrisector,
  kBoundaryPoint,
  kHangingNode
};

struct TopologyGeometry {
  struct Segment {
    Vec2 a, b;
    MarkKind kind;
  };
  struct Point {
    Vec2 p;
    MarkKind kind;
  };
  std::vector<Segment> segments;
  std::vector<Point> points;
  // Uniform grid over the marks: each bin lists the segments and points whose bounding box
  // touches it.
  BinGrid grid;
  std::vector<std::vector<uint32_t>> segment_bins, point_bins;
};

namespace {

// Coverage of a mark of half-width `half` (world) at distance d, antialiased over one pixel.
double coverage(double d, double half, double pixel) {
  return std::clamp(0.5 + (half - d) / std::max(pixel, 1e-300), 0.0, 1.0);
}

}  // namespace

std::shared_ptr<const TopologyGeometry> prepare_topology(const TopologyLayer& layer,
                                                         const Segmentation& seg,
                                                         const CellGeometry& cells) {
  auto g = std::make_shared<TopologyGeometry>();
  for (const SegLine& line : seg.lines) {
    MarkKind kind;
    if (line.origin == LineOrigin::kSeparatrix) {
      if (!layer.separatrices) continue;
      kind = line.field == EigenField::kMajor ? MarkKind::kMajor : MarkKind::kMinor;
    } else if (line.origin == LineOrigin::kRefinement) {
      if (!layer.refinement_lines) continue;
      kind = MarkKind::kRefinement;
    } else {
      if (!layer.domain_boundary) continue;
      kind = MarkKind::kRefinement;
    }
    for (std::size_t i = 0; i + 1 < line.points.size(); ++i)
      g->segments.push_back({line.points[i], line.points[i + 1], kind});
  }
  if (layer.degenerate_points)
    for (const DegeneratePoint& d : seg.degenerate.points)
      // Positive index (wedge, centre) as a wedge mark, negative as a trisector; structures
      // of index 0 and unstable points have no eigenvector pattern to mark.
      if (d.index2 != 0)
        g->points.push_back({d.position, d.index2 > 0 ? MarkKind::kWedge : MarkKind::kTrisector});
  if (layer.boundary_points)
    for (const auto& chain : cells.chains)
      for (const Vec2& p : chain) g->points.push_back({p, MarkKind::kBoundaryPoint});
  if (layer.hanging_nodes)
    for (const Cell& c : seg.cells)
      for (const Vec2& p : c.hanging_nodes) g->points.push_back({p, MarkKind::kHangingNode});

  Box2 box;
  for (const auto& s : g->segments) box.add(s.a), box.add(s.b);
  for (const auto& p : g->points) box.add(p.p);
  if (box.empty()) box.lo = {0, 0}, box.hi = {1, 1};
  const Vec2 lo = box.lo, hi = box.hi;
  const double extent = std::max({hi.x - lo.x, hi.y - lo.y, 1e-12});
  g->grid = BinGrid::with_bin_size(lo, hi, extent / 128);
  g->segment_bins.resize(g->grid.size());
  g->point_bins.resize(g->grid.size());
  for (uint32_t i = 0; i < g->segments.size(); ++i) {
    const auto& s = g->segments[i];
    g->grid.for_each_bin({std::min(s.a.x, s.b.x), std::min(s.a.y, s.b.y)},
                         {std::max(s.a.x, s.b.x), std::max(s.a.y, s.b.y)},
                         [&](std::size_t bin) { g->segment_bins[bin].push_back(i); });
  }
  for (uint32_t i = 0; i < g->points.size(); ++i)
    g->point_bins[g->grid.bin_of(g->points[i].p)].push_back(i);
  return g;
}

Rgba shade(const TopologyLayer& layer, const TopologyGeometry* marks, const ShadingPoint& p) {
  if (!marks || !(p.pixel_world > 0)) return {};
  const TopologyGeometry& g = *marks;
  const double pixel = p.pixel_world;
  const double line_half = 0.5 * layer.line_width_px * pixel;
  const double reach =
      std::max({line_half, layer.point_radius_px * pixel, layer.boundary_point_radius_px * pixel,
                (layer.hanging_node_radius_px + 1) * pixel}) +
      pixel;
  const Vec2 query_lo{p.position.x - reach, p.position.y - reach},
      query_hi{p.position.x + reach, p.position.y + reach};
  Rgba result;
  // Lines first, points on top; within each, the strongest coverage of each colour wins, so
  // the result does not depend on the order segments were stored in.
  double best[3] = {0, 0, 0};  // major, minor, refinement
  g.grid.for_each_bin(query_lo, query_hi, [&](std::size_t bin) {
    for (uint32_t i : g.segment_bins[bin]) {
      const auto& s = g.segments[i];
      const double c = coverage(distance_to_segment(p.position, s.a, s.b), line_half, pixel);
      double& b = best[static_cast<int>(s.kind)];
      b = std::max(b, c);
    }
  });
  result = over(opaque(layer.refinement_color, best[2]), result);
  result = over(opaque(layer.minor_color, best[1]), result);
  result = over(opaque(layer.major_color, best[0]), result);
  double wedge = 0, trisector = 0, dot_cover = 0, ring = 0;
  g.grid.for_each_bin(query_lo, query_hi, [&](std::size_t bin) {
    for (uint32_t i : g.point_bins[bin]) {
      const auto& q = g.points[i];
      const double d = length(p.position - q.p);
      if (q.kind == MarkKind::kHangingNode)  // a ring 2 px wide: the stripes show inside
        ring = std::max(ring,
                        coverage(std::abs(d - layer.hanging_node_radius_px * pixel), pixel, pixel));
      else if (q.kind == MarkKind::kBoundaryPoint)
        dot_cover = std::max(dot_cover, coverage(d, layer.boundary_point_radius_px * pixel, pixel));
      else if (q.kind == MarkKind::kWedge)
        wedge = std::max(wedge, coverage(d, layer.point_radius_px * pixel, pixel));
      else
        trisector = std::max(trisector, coverage(d, layer.point_radius_px * pixel, pixel));
    }
  });
  result = over(opaque(layer.boundary_point_color, dot_cover), result);
  result = over(opaque(layer.wedge_color, wedge), result);
  result = over(opaque(layer.trisector_color, trisector), result);
  result = over(opaque(layer.hanging_node_color, ring), result);
  return result;
}

void read_params(JsonReader& r, TopologyLayer& t, const LayerReadContext&) {
  r.boolean("separatrices", t.separatrices);
  r.boolean("refinement_lines", t.refinement_lines);
  r.boolean("domain_boundary", t.domain_boundary);
  r.number("line_width_px", t.line_width_px, 0, 1000);
  t.major_color = read_rgb(r, "major_color", t.major_color);
  t.minor_color = read_rgb(r, "minor_color", t.minor_color);
  t.refinement_color = read_rgb(r, "refinement_color", t.refinement_color);
  r.boolean("degenerate_points", t.degenerate_points);
  r.number("point_radius_px", t.point_radius_px, 0, 1000);
  t.wedge_color = read_rgb(r, "wedge_color", t.wedge_color);
  t.trisector_color = read_rgb(r, "trisector_color", t.trisector_color);
  r.boolean("boundary_points", t.boundary_points);
  r.number("boundary_point_radius_px", t.boundary_point_radius_px, 0, 1000);
  t.boundary_point_color = read_rgb(r, "boundary_point_color", t.boundary_point_color);
  r.boolean("hanging_nodes", t.hanging_nodes);
  r.number("hanging_node_radius_px", t.hanging_node_radius_px, 0, 1000);
  t.hanging_node_color = read_rgb(r, "hanging_node_color", t.hanging_node_color);
}

}  // namespace tl
