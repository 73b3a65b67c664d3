#include "segmentation/segmentation.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include "core/error.h"
#include "field/eigen2.h"
#include "field/geometry2.h"
#include "field/invariants.h"
#include "field/mesh_metrics.h"
#include "segmentation/map_faces.h"
#include "segmentation/planar_map.h"
#include "segmentation/refiner.h"

namespace tl {

const char* to_string(LineOrigin o) {
  return o == LineOrigin::kBoundary     ? "boundary"
         : o == LineOrigin::kSeparatrix ? "separatrix"
                                        : "refinement";
}
const char* to_string(SideKind k) {
  return k == SideKind::kBoundary ? "boundary" : k == SideKind::kMajor ? "major" : "minor";
}
const char* to_string(CellClass c) {
  switch (c) {
    case CellClass::kQuad:
      return "quad";
    case CellClass::kBoundary:
      return "boundary";
    case CellClass::kDegenerate:
      return "degenerate";
    case CellClass::kOther:
      return "other";
  }
  return "?";
}

std::vector<Vec2> chain_loop_polygon(const Segmentation& s, const std::vector<ChainUse>& loop) {
  std::vector<Vec2> poly;
  for (const ChainUse& u : loop) {
    const auto& pts = s.chains[u.chain].points;
    if (u.reversed)
      poly.insert(poly.end(), pts.rbegin(), pts.rend() - 1);
    else
      poly.insert(poly.end(), pts.begin(), pts.end() - 1);
  }
  return poly;
}

std::vector<Vec2> cell_polygon(const Segmentation& s, const Cell& c) {
  return chain_loop_polygon(s, c.outer);
}

namespace {

void validate(const SegmentationParams& p) {
  const RefineParams& r = p.refine;
  const auto fail = [](const std::string& key, const std::string& what, const std::string& fix) {
    throw InputError("", key, what, fix);
  };
  if (r.scalars.empty())
    fail("refine.scalars", "at least one scalar is needed", "use e.g. [\"tauR\"]");
  if (!(r.accuracy > 0) || !std::isfinite(r.accuracy))
    fail("refine.accuracy", "must be positive", "use e.g. 0.25");
  if (r.max_area < 0 || r.min_area < 0)
    fail("refine.max_area/min_area", "must not be negative", "use 0 for the defaults");
  if (r.max_area > 0 && r.min_area > r.max_area)
    fail("refine.min_area", "exceeds max_area", "choose min_area < max_area");
}

// Sides: maximal runs of chains of the same kind around the outer boundary.
void describe_cell(const Segmentation& seg, const MapSnapshot& snap, Cell& cell) {
  const auto kind_of = [&](uint32_t chain) {
    const SegLine& l = seg.lines[snap.chains[chain].line];
    if (l.origin == LineOrigin::kBoundary) return SideKind::kBoundary;
    return l.field == EigenField::kMajor ? SideKind::kMajor : SideKind::kMinor;
  };
  const auto& uses = cell.outer;
  const std::size_t n = uses.size();
  std::size_t start = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (kind_of(uses[i].chain) != kind_of(uses[(i + n - 1) % n].chain)) {
      start = i;
      break;
    }
  for (std::size_t k = 0; k < n; ++k) {
    const ChainUse& u = uses[(start + k) % n];
    const SideKind kind = kind_of(u.chain);
    const auto& pts = snap.chains[u.chain].points;
    const Vec2 first = u.reversed ? pts.back() : pts.front();
    if (cell.sides.empty() || cell.sides.back().kind != kind) {
      cell.sides.push_back({kind, {first}});
    } else if (snap.chain_degrees[u.chain][u.reversed ? 1 : 0] >= 3) {
      // The side runs straight on through a node where another edge leaves: a T-junction.
      cell.hanging_nodes.push_back(first);
    }
    auto& side = cell.sides.back().points;
    if (u.reversed)
      side.insert(side.end(), pts.rbegin() + 1, pts.rend());
    else
      side.insert(side.end(), pts.begin() + 1, pts.end());
  }
}

}  // namespace

namespace {

// The lines the planar map starts from: the boundary loops first, then the separatrices.
void initial_lines(const TensorField2& field, const TopologyGraph& topology,
                   std::vector<SegLine>& lines) {
  const double h = mean_edge_length(field.mesh);
  for (const BoundaryLoop& loop : topology.boundary) {
    SegLine l;
    l.origin = LineOrigin::kBoundary;
    for (uint32_t v : loop.vertices) l.points.push_back(field.mesh.points[v]);
    l.points.push_back(field.mesh.points[loop.vertices.front()]);
    lines.push_back(std::move(l));
  }
  for (const Separatrix& s : topology.separatrices) {
    SegLine l;
    // A centre's spokes are refinement lines: they make its sectors but are not topology.
    l.origin = topology.degenerate.points[s.from].rays[s.ray].spoke ? LineOrigin::kRefinement
                                                                    : LineOrigin::kSeparatrix;
    l.field = s.line.field;
    l.stop = s.line.stop;
    l.from = s.from;
    l.ray = s.ray;
    l.points = s.line.points;
    // A line clipped at the boundary ends a hair inside it: push the end a little beyond so
    // the exact arrangement sees the crossing (the piece outside is pruned).
    if (l.stop == StopReason::kBoundary && l.points.size() >= 2) {
      const Vec2 a = l.points[l.points.size() - 2], b = l.points.back();
      const double len = length(b - a);
      if (len > 0) l.points.back() = b + (1e-6 * h / len) * (b - a);
    }
    lines.push_back(std::move(l));
  }
}

// The planar map of the lines, pruned of dangling pieces.
void insert_lines(const std::vector<SegLine>& lines, PlanarMap& map) {
  std::vector<std::vector<Vec2>> polylines;
  std::vector<int> ids;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    polylines.push_back(lines[i].points);
    ids.push_back(static_cast<int>(i));
  }
  map.insert(polylines, ids);
  map.prune();
}

// A cell's class (segmentation.h): degenerate, boundary, quad or other.
CellClass classify(const Cell& cell) {
  bool on_boundary = false;
  for (const CellSide& s : cell.sides) on_boundary |= s.kind == SideKind::kBoundary;
  bool alternating = cell.sides.size() == 4;
  for (std::size_t i = 0; alternating && i < 4; ++i)
    alternating = cell.sides[i].kind != SideKind::kBoundary &&
                  cell.sides[i].kind != cell.sides[(i + 1) % 4].kind;
  if (!cell.degenerate_points.empty()) return CellClass::kDegenerate;
  if (on_boundary) return CellClass::kBoundary;
  if (alternating && cell.holes.empty()) return CellClass::kQuad;
  return CellClass::kOther;
}

// The final cells: every face of the map inside the domain, described and classified.
void collect_cells(PlanarMap& map, Refiner& refiner, Segmentation& seg) {
  MapSnapshot snap = map.snapshot();
  seg.stats.arrangement_edges = map.edge_count();
  const auto stats = refiner.face_stats(snap);
  std::vector<Vec2> degenerate_positions;
  for (const DegeneratePoint& d : seg.degenerate.points) degenerate_positions.push_back(d.position);
  const std::vector<int> holding = map.locate(degenerate_positions);
  seg.chains = snap.chains;
  for (std::size_t fi = 0; fi < snap.faces.size(); ++fi) {
    const MapFace& f = snap.faces[fi];
    if (!f.inside_domain) continue;
    Cell cell;
    cell.id = static_cast<uint32_t>(seg.cells.size());
    cell.outer = f.outer;
    cell.holes = f.holes;
    cell.area = f.area;
    cell.scalar_min = stats[fi].min;
    cell.scalar_max = stats[fi].max;
    describe_cell(seg, snap, cell);
    for (uint32_t v : stats[fi].vertices)
      cell.split_refused |= refiner.refused_seeds().count(v) > 0;
    // Degenerate points inside the cell or within the snap radius of its boundary (lines
    // that end at a point end exactly on it; lines that pass a point closely belong to it
    // just the same: the eigenvectors there are too weak to texture).
    const FaceRegion region = region_of(snap, seg.lines, f);
    for (std::size_t d = 0; d < degenerate_positions.size(); ++d)
      if (holding[d] == static_cast<int>(fi) ||
          region.distance_to_boundary(degenerate_positions[d]) <=
              std::max(seg.tensorline.snap_radius, seg.degenerate.points[d].radius))
        cell.degenerate_points.push_back(static_cast<int>(d));
    cell.cls = classify(cell);
    seg.cells.push_back(std::move(cell));
  }
}

}  // namespace

// The steps of segmentation.h, in order.
Segmentation segment_field(const TensorField2& input, const SegmentationParams& params,
                           const SegmentationProgress& progress) {
  const auto say = [&](const std::string& what) {
    if (progress) progress(what);
  };
  validate(params);
  const auto t0 = Clock::now();
  Segmentation seg;
  seg.scale = resolve_field_scale(input, params.scale, "field");
  // Every decision below is made on the field in its own scale (field_scale.h).
  const ScaledField scaled = scaled_field(input, seg.scale);
  const TensorField2& field = scaled.field;
  const MeshTensorSource source(field);
  SegmentationParams p = params;
  p.topology.tensorline.relative_shear_constant = scaled.relative_shear_constant;
  say("degenerate points and separatrices");
  const TopologyGraph topology = compute_topology(field, source, p.topology);
  seg.degenerate = topology.degenerate;
  seg.tensorline = topology.tensorline;
  seg.duplicate_separatrices = topology.duplicates_dropped;
  seg.joined_separatrices = topology.joined;
  seg.stats.seconds_topology = since(t0);

  const auto t1 = Clock::now();
  initial_lines(field, topology, seg.lines);
  say("arrangement");
  std::vector<LineOrigin> origins;
  for (const SegLine& l : seg.lines) origins.push_back(l.origin);
  PlanarMap map(origins);
  insert_lines(seg.lines, map);
  seg.stats.seconds_arrangement = since(t1);

  const auto t2 = Clock::now();
  Refiner refiner(field, source, p, topology, seg.lines, map, seg.stats, say);
  refiner.split_until_stable();
  refiner.merge_until_stable();
  seg.stats.min_area = refiner.min_area();
  seg.stats.min_width = refiner.min_width();
  seg.stats.seconds_refine = since(t2);

  collect_cells(map, refiner, seg);
  seg.stats.seconds_total = since(t0);
  return seg;
}

}  // namespace tl
