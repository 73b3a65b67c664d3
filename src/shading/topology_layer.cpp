#include "shading/topology_layer.h"

#include <algorithm>
#include <cmath>

namespace tl {

enum class MarkKind { kMajor, kMinor, kRefinement, kWedge, kTrisector, kBoundaryPoint };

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
  // Uniform grid over the domain: each bin lists the segments and points whose bounding box
  // touches it.
  double x0 = 0, y0 = 0, bin = 1;
  int nx = 1, ny = 1;
  std::vector<std::vector<uint32_t>> segment_bins, point_bins;

  int bin_x(double x) const { return std::clamp(static_cast<int>((x - x0) / bin), 0, nx - 1); }
  int bin_y(double y) const { return std::clamp(static_cast<int>((y - y0) / bin), 0, ny - 1); }
};

namespace {

double distance_to_segment(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double len2 = dot(ab, ab);
  const double t = len2 > 0 ? std::clamp(dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return length(p - (a + t * ab));
}

// Coverage of a mark of half-width `half` (world) at distance d, antialiased over one pixel.
double coverage(double d, double half, double pixel) {
  return std::clamp(0.5 + (half - d) / std::max(pixel, 1e-300), 0.0, 1.0);
}

}  // namespace

void prepare_topology(TopologyLayer& layer, const Segmentation& seg, const CellGeometry& cells) {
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
      if (d.type != DegenerateType::kUnstable)
        g->points.push_back({d.position, d.type == DegenerateType::kWedge ? MarkKind::kWedge
                                                                          : MarkKind::kTrisector});
  if (layer.boundary_points)
    for (const auto& chain : cells.chains)
      for (const Vec2& p : chain) g->points.push_back({p, MarkKind::kBoundaryPoint});

  double x1 = -INFINITY, y1 = -INFINITY;
  g->x0 = g->y0 = INFINITY;
  const auto grow = [&](Vec2 p) {
    g->x0 = std::min(g->x0, p.x), g->y0 = std::min(g->y0, p.y);
    x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
  };
  for (const auto& s : g->segments) grow(s.a), grow(s.b);
  for (const auto& p : g->points) grow(p.p);
  if (!(x1 >= g->x0)) g->x0 = g->y0 = 0, x1 = y1 = 1;
  const double extent = std::max({x1 - g->x0, y1 - g->y0, 1e-12});
  g->bin = extent / 128;
  g->nx = static_cast<int>((x1 - g->x0) / g->bin) + 1;
  g->ny = static_cast<int>((y1 - g->y0) / g->bin) + 1;
  g->segment_bins.resize(static_cast<std::size_t>(g->nx * g->ny));
  g->point_bins.resize(g->segment_bins.size());
  for (uint32_t i = 0; i < g->segments.size(); ++i) {
    const auto& s = g->segments[i];
    for (int y = g->bin_y(std::min(s.a.y, s.b.y)); y <= g->bin_y(std::max(s.a.y, s.b.y)); ++y)
      for (int x = g->bin_x(std::min(s.a.x, s.b.x)); x <= g->bin_x(std::max(s.a.x, s.b.x)); ++x)
        g->segment_bins[static_cast<std::size_t>(y * g->nx + x)].push_back(i);
  }
  for (uint32_t i = 0; i < g->points.size(); ++i)
    g->point_bins[static_cast<std::size_t>(g->bin_y(g->points[i].p.y) * g->nx +
                                           g->bin_x(g->points[i].p.x))]
        .push_back(i);
  layer.geometry = g;
}

Rgba shade_topology(const TopologyLayer& layer, const ShadingPoint& p) {
  if (!layer.geometry || !(p.pixel_world > 0)) return {};
  const TopologyGeometry& g = *layer.geometry;
  const double pixel = p.pixel_world;
  const double line_half = 0.5 * layer.line_width_px * pixel;
  const double reach =
      std::max({line_half, layer.point_radius_px * pixel, layer.boundary_point_radius_px * pixel}) +
      pixel;
  const int bx0 = g.bin_x(p.position.x - reach), bx1 = g.bin_x(p.position.x + reach);
  const int by0 = g.bin_y(p.position.y - reach), by1 = g.bin_y(p.position.y + reach);
  Rgba result;
  // Lines first, points on top; within each, the strongest coverage of each colour wins, so
  // the result does not depend on the order segments were stored in.
  double best[3] = {0, 0, 0};  // major, minor, refinement
  for (int y = by0; y <= by1; ++y)
    for (int x = bx0; x <= bx1; ++x)
      for (uint32_t i : g.segment_bins[static_cast<std::size_t>(y * g.nx + x)]) {
        const auto& s = g.segments[i];
        const double c = coverage(distance_to_segment(p.position, s.a, s.b), line_half, pixel);
        double& b = best[static_cast<int>(s.kind)];
        b = std::max(b, c);
      }
  result = over(opaque(layer.refinement_color, best[2]), result);
  result = over(opaque(layer.minor_color, best[1]), result);
  result = over(opaque(layer.major_color, best[0]), result);
  double wedge = 0, trisector = 0, dot_cover = 0;
  for (int y = by0; y <= by1; ++y)
    for (int x = bx0; x <= bx1; ++x)
      for (uint32_t i : g.point_bins[static_cast<std::size_t>(y * g.nx + x)]) {
        const auto& q = g.points[i];
        const double d = length(p.position - q.p);
        if (q.kind == MarkKind::kBoundaryPoint)
          dot_cover =
              std::max(dot_cover, coverage(d, layer.boundary_point_radius_px * pixel, pixel));
        else if (q.kind == MarkKind::kWedge)
          wedge = std::max(wedge, coverage(d, layer.point_radius_px * pixel, pixel));
        else
          trisector = std::max(trisector, coverage(d, layer.point_radius_px * pixel, pixel));
      }
  result = over(opaque(layer.boundary_point_color, dot_cover), result);
  result = over(opaque(layer.wedge_color, wedge), result);
  result = over(opaque(layer.trisector_color, trisector), result);
  return result;
}

}  // namespace tl
