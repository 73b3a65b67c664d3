#include "cells/cell_geometry.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>

#include "cells/barycentroid.h"
#include "cells/parameterize.h"
#include "cells/triangulate.h"
#include "core/error.h"
#include "field/invariants.h"
#include "field/mesh_metrics.h"
#include "field/point_locator.h"

namespace tl {

const char* to_string(Parameterization p) {
  return p == Parameterization::kQuad       ? "quad"
         : p == Parameterization::kFallback ? "fallback"
                                            : "none";
}

namespace {

// Below this relative shear the resampling's angle criterion is not applied.
constexpr double kMinRelativeShearForAngle = 1e-2;

SideKind kind_of(const Segmentation& seg, uint32_t chain) {
  const SegLine& l = seg.lines[seg.chains[chain].line];
  if (l.origin == LineOrigin::kBoundary) return SideKind::kBoundary;
  return l.field == EigenField::kMajor ? SideKind::kMajor : SideKind::kMinor;
}

// A loop of resampled chains, and for each point the kind of the edge leaving it.
struct Loop {
  std::vector<Vec2> points;
  std::vector<SideKind> kinds;
};

Loop assemble(const Segmentation& seg, const std::vector<std::vector<Vec2>>& chains,
              const std::vector<ChainUse>& uses) {
  Loop loop;
  for (const ChainUse& u : uses) {
    const auto& pts = chains[u.chain];
    const SideKind k = kind_of(seg, u.chain);
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
      loop.points.push_back(u.reversed ? pts[pts.size() - 1 - i] : pts[i]);
      loop.kinds.push_back(k);
    }
  }
  return loop;
}

// Corners of the outer loop: where the kind changes, and inside boundary runs where the
// boundary turns sharply.
std::vector<std::size_t> corners_of(const Loop& loop, double corner_angle) {
  std::vector<std::size_t> corners;
  const std::size_t n = loop.points.size();
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t prev = (i + n - 1) % n;
    if (loop.kinds[i] != loop.kinds[prev]) {
      corners.push_back(i);
    } else if (loop.kinds[i] == SideKind::kBoundary) {
      const Vec2 in = loop.points[i] - loop.points[prev],
                 out = loop.points[(i + 1) % n] - loop.points[i];
      if (std::abs(std::atan2(cross(in, out), dot(in, out))) > corner_angle) corners.push_back(i);
    }
  }
  return corners;
}

struct Context {
  const TensorField2& field;
  const Segmentation& seg;
  const CellParams& params;
  const PointLocator& locator;
  const std::vector<std::vector<Vec2>>& chains;
  double spacing;
};

SymTensor2 tensor_at(const Context& ctx, Vec2 p) {
  if (auto t = interpolate(ctx.field, ctx.locator, p)) return *t;
  // A point a hair outside the mesh (a resampling chord across a concave bend of the domain
  // boundary): take the nearest vertex. Rare, so a plain scan.
  double best = 1e300;
  SymTensor2 out;
  for (std::size_t i = 0; i < ctx.field.mesh.points.size(); ++i) {
    const double d = length(ctx.field.mesh.points[i] - p);
    if (d < best) best = d, out = ctx.field.tensors[i];
  }
  return out;
}

// A triangle whose three corners all lie on the outer loop within one side (an ear along a
// concave side) would collapse onto the square's edge in (s, t): each such triangle gets an
// interior vertex, and the cell is triangulated again.
void remove_ears(const Loop& outer, const std::vector<std::vector<Vec2>>& loops, double spacing,
                 CellTriangulation& tri) {
  const std::size_t n = outer.points.size();
  const auto same_side = [&](uint32_t a, uint32_t b) {
    if (a >= n || b >= n) return false;
    // No kind change between the two loop positions (going the short way round).
    const std::size_t lo = std::min(a, b), hi = std::max(a, b);
    const bool wrap = hi - lo > n / 2;
    const std::size_t stop = wrap ? (lo + 1) % n : (hi + 1) % n;
    for (std::size_t i = wrap ? hi : (lo + 1) % n; i != stop; i = (i + 1) % n)
      if (outer.kinds[i] != outer.kinds[(i + n - 1) % n]) return false;
    return true;
  };
  std::vector<Vec2> ears;
  for (const auto& t : tri.triangles)
    if (t[0] < n && t[1] < n && t[2] < n && same_side(t[0], t[1]) && same_side(t[1], t[2]) &&
        same_side(t[0], t[2]))
      ears.push_back((1.0 / 3) * (tri.points[t[0]] + tri.points[t[1]] + tri.points[t[2]]));
  if (!ears.empty()) tri = triangulate_cell(loops, spacing, ears);
}

// Barycentroid: candidates are triangle centroids (inside by construction), every (T/128)-th
// triangle's, so fewer than 256 (where the descent starts: barycentroid.h); the distance
// polygon is the outer loop thinned to at most 256 vertices.
void place_barycentroid(const Context& ctx, const Loop& outer,
                        const std::vector<std::vector<Vec2>>& loops, CellMesh& m) {
  std::vector<Vec2> candidates;
  const std::size_t stride = std::max<std::size_t>(1, m.triangles.size() / 128);
  for (std::size_t i = 0; i < m.triangles.size(); i += stride) {
    const auto& t = m.triangles[i];
    candidates.push_back((1.0 / 3) * (m.points[t[0]] + m.points[t[1]] + m.points[t[2]]));
  }
  std::vector<Vec2> thin;
  const std::size_t step = std::max<std::size_t>(1, outer.points.size() / 256);
  for (std::size_t i = 0; i < outer.points.size(); i += step) thin.push_back(outer.points[i]);
  std::vector<std::vector<Vec2>> holes(loops.begin() + 1, loops.end());
  BarycentroidResult b = barycentroid(thin.size() >= 3 ? thin : outer.points, candidates, holes);
  // The thinned polygon may admit points just outside the true one: check, fall back.
  bool inside = false;
  for (const auto& t : m.triangles) {
    const Vec2 a = m.points[t[0]], bb = m.points[t[1]], c = m.points[t[2]];
    const double w0 = cross(bb - b.point, c - b.point), w1 = cross(c - b.point, a - b.point),
                 w2 = cross(a - b.point, bb - b.point);
    if (w0 >= 0 && w1 >= 0 && w2 >= 0) {
      inside = true;
      break;
    }
  }
  if (!inside) b.point = candidates.front();
  m.barycentroid = b.point;
  m.barycentroid_tensor = tensor_at(ctx, m.barycentroid);
  m.frame = eigen_decompose(m.barycentroid_tensor);
}

// Which pair of opposite sides between the four corners runs along the major field (0: the
// sides from corners 0 and 2; 1: from 1 and 3): by the sides' kinds, and for boundary sides by
// how well they follow the major eigenvector.
int major_side_pair(const Context& ctx, const Loop& outer,
                    const std::vector<std::size_t>& corners) {
  double score[2] = {0, 0};
  for (int k = 0; k < 4; ++k) {
    const std::size_t a = corners[k];
    const SideKind kind = outer.kinds[a];
    double s = 0;
    if (kind == SideKind::kMajor) {
      s = 1;
    } else if (kind == SideKind::kMinor) {
      s = -1;
    } else {
      const Vec2 dir = outer.points[corners[(k + 1) % 4]] - outer.points[a];
      const Eigen2 e = eigen_decompose(tensor_at(ctx, outer.points[a] + 0.5 * dir));
      const double l = length(dir);
      s = l > 0 ? (std::abs(dot(e.major, dir)) - std::abs(dot(e.minor, dir))) / l : 0;
    }
    score[k % 2] += s;
  }
  return score[0] >= score[1] ? 0 : 1;
}

// (s, t) of a quad-like cell with four corners: its triangulation mapped onto the unit square,
// the major sides at the bottom and top. False (with m.flipped set) when the map folds, or the
// cell is no such quad.
// Whether the outer loop visits its points in order, each once: a point stored once for two
// loop points in a row (two arrangement vertices a rounding apart, where mirror-image lines meet
// a third from either side) is still in order; a loop that comes back to a point it left
// (pinched) is not, and cannot map onto the square's boundary.
bool visits_in_order(const std::vector<uint32_t>& loop_index, std::size_t n) {
  if (n == 0 || loop_index[0] != 0) return false;
  for (std::size_t i = 1; i < n; ++i) {
    const uint32_t step = loop_index[i] - loop_index[i - 1];
    if (step > 1 && !(i == n - 1 && loop_index[i] == 0)) return false;
  }
  return true;
}

bool map_quad_cell(const Context& ctx, const Cell& cell, const Loop& outer,
                   const std::vector<uint32_t>& loop_index, CellMesh& m) {
  const bool quad_like = cell.cls == CellClass::kQuad || cell.cls == CellClass::kBoundary;
  if (!quad_like) return false;
  const std::vector<std::size_t> corners =
      corners_of(outer, ctx.params.corner_angle_degrees * std::numbers::pi / 180);
  if (corners.size() != 4 || !cell.holes.empty() ||
      !visits_in_order(loop_index, outer.points.size()))
    return false;
  const int first = major_side_pair(ctx, outer, corners);  // the bottom side
  QuadMapInput in;
  in.points = &m.points;
  in.triangles = &m.triangles;
  in.boundary_points = m.outer_points;
  for (int k = 0; k < 4; ++k) in.corners[k] = loop_index[corners[(first + k) % 4]];
  for (int k = 0; k < 4; ++k)
    if (in.corners[k] == in.corners[(k + 1) % 4]) return false;  // two corners on one point
  int flipped = 0;
  std::vector<Vec2> st = map_quad_to_unit_square(in, &flipped);
  if (st.empty() || flipped != 0) {
    m.flipped = flipped;
    return false;
  }
  m.st = std::move(st);
  m.parameterization = Parameterization::kQuad;
  return true;
}

// Fallback (s, t): coordinates in the barycentroid's eigen frame, scaled into [0, 1].
void frame_coordinates(CellMesh& m) {
  double extent = 0;
  for (const Vec2& p : m.points)
    extent = std::max({extent, std::abs(dot(p - m.barycentroid, m.frame.major)),
                       std::abs(dot(p - m.barycentroid, m.frame.minor))});
  const double scale = extent > 0 ? 0.5 / extent : 1;
  m.st.resize(m.points.size());
  for (std::size_t i = 0; i < m.points.size(); ++i)
    m.st[i] = {0.5 + scale * dot(m.points[i] - m.barycentroid, m.frame.major),
               0.5 + scale * dot(m.points[i] - m.barycentroid, m.frame.minor)};
  m.parameterization = Parameterization::kFallback;
}

CellMesh build_one(const Context& ctx, const Cell& cell) {
  CellMesh m;
  m.cell = cell.id;
  m.cls = cell.cls;
  const Loop outer = assemble(ctx.seg, ctx.chains, cell.outer);
  std::vector<std::vector<Vec2>> loops = {outer.points};
  for (const auto& h : cell.holes) loops.push_back(assemble(ctx.seg, ctx.chains, h).points);
  if (outer.points.size() < 3) return m;
  CellTriangulation tri = triangulate_cell(loops, ctx.spacing);
  if (tri.triangles.empty()) return m;
  remove_ears(outer, loops, ctx.spacing, tri);
  m.points = tri.points;
  m.triangles = tri.triangles;
  // The outer loop's distinct points come first in `points` (a pinched loop, or a hole that
  // touches it, visits a point twice, and the triangulation stores it once).
  for (std::size_t i = 0; i < outer.points.size(); ++i)
    m.outer_points = std::max<std::size_t>(m.outer_points, tri.loop_index[i] + 1);
  m.boundary_points = tri.boundary_points;
  for (const auto& t : m.triangles)
    m.area += 0.5 * cross(m.points[t[1]] - m.points[t[0]], m.points[t[2]] - m.points[t[0]]);
  m.tensors.reserve(m.points.size());
  for (const Vec2& p : m.points) m.tensors.push_back(tensor_at(ctx, p));
  place_barycentroid(ctx, outer, loops, m);
  if (!map_quad_cell(ctx, cell, outer, tri.loop_index, m)) frame_coordinates(m);
  return m;
}

}  // namespace

CellGeometry build_cell_geometry(const TensorField2& field, const Segmentation& seg,
                                 const CellParams& params) {
  const auto t0 = std::chrono::steady_clock::now();
  CellGeometry g;
  const double h = mean_edge_length(field.mesh);
  const double d_min = params.resample.d_min > 0 ? params.resample.d_min : 0.5 * h;
  const double d_max = params.resample.d_max > 0 ? params.resample.d_max : 1.5 * h;
  if (!(d_min > 0) || !(d_max >= d_min) || !std::isfinite(d_max))
    throw InputError("", "cells.resample",
                     "need 0 < d_min ≤ d_max, got d_min = " + std::to_string(d_min) +
                         ", d_max = " + std::to_string(d_max),
                     "use 0 for the defaults (0.5 and 1.5 mean edge lengths)");
  g.stats.d_min = d_min, g.stats.d_max = d_max;
  const PointLocator locator(field.mesh);

  // Each chain once, so that neighbouring cells share its vertices exactly. A chain beside a
  // cell narrower than two spacings (mean width 2·area/perimeter below 2·d_max) keeps its own
  // vertices, so that thin and tiny cells keep their shape and area.
  std::vector<double> chain_length(seg.chains.size(), 0.0),
      chain_cell_width(seg.chains.size(), 1e300);
  for (std::size_t c = 0; c < seg.chains.size(); ++c)
    for (std::size_t i = 0; i + 1 < seg.chains[c].points.size(); ++i)
      chain_length[c] += length(seg.chains[c].points[i + 1] - seg.chains[c].points[i]);
  for (const Cell& cell : seg.cells) {
    std::vector<uint32_t> used;
    for (const ChainUse& u : cell.outer) used.push_back(u.chain);
    for (const auto& hole : cell.holes)
      for (const ChainUse& u : hole) used.push_back(u.chain);
    double perimeter = 0;
    for (uint32_t c : used) perimeter += chain_length[c];
    const double width = perimeter > 0 ? 2 * cell.area / perimeter : 0;
    for (uint32_t c : used) chain_cell_width[c] = std::min(chain_cell_width[c], width);
  }
  g.chains.resize(seg.chains.size());
  std::vector<int> kept(seg.chains.size(), 0);
  tbb::parallel_for(std::size_t{0}, seg.chains.size(), [&](std::size_t c) {
    const SegLine& line = seg.lines[seg.chains[c].line];
    std::function<bool(Vec2, Vec2&)> direction;
    if (line.origin != LineOrigin::kBoundary) {
      direction = [&, major = line.field == EigenField::kMajor](Vec2 p, Vec2& dir) {
        const auto t = interpolate(field, locator, p);
        if (!t) return false;
        const Eigen2 e = eigen_decompose(*t);
        // Near isotropy the eigenvector direction means nothing: no angle test there. τ_R with
        // the segmentation's A, in the field's units (A = 1 made this depend on the unit).
        if (compute_invariants(e, seg.scale.relative_shear_constant).tau_r <
            kMinRelativeShearForAngle)
          return false;
        dir = major ? e.major : e.minor;
        return true;
      };
    }
    if (chain_cell_width[c] < 2 * d_max) {
      g.chains[c] = seg.chains[c].points;  // beside a tiny cell: the exact vertices, unchanged
      return;
    }
    ResampleResult r = resample_polyline(seg.chains[c].points, d_min, d_max,
                                         params.resample.max_angle_degrees, direction);
    g.chains[c] = std::move(r.points);
    kept[c] = r.kept_by_angle;
  });
  for (int k : kept) g.stats.kept_by_angle += k;

  const Context ctx{field,   seg,      params,
                    locator, g.chains, params.steiner_spacing > 0 ? params.steiner_spacing : d_max};
  g.cells.resize(seg.cells.size());
  // One task per cell, writing its own slot: the result does not depend on the thread count.
  tbb::parallel_for(std::size_t{0}, seg.cells.size(),
                    [&](std::size_t i) { g.cells[i] = build_one(ctx, seg.cells[i]); });
  for (const CellMesh& m : g.cells) {
    g.stats.vertices += m.points.size();
    g.stats.triangles += m.triangles.size();
    (m.parameterization == Parameterization::kQuad       ? g.stats.quad
     : m.parameterization == Parameterization::kFallback ? g.stats.fallback
                                                         : g.stats.none) += 1;
  }
  g.stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return g;
}

}  // namespace tl
