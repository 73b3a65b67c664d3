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
#include "segmentation/planar_map.h"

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

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

std::vector<Vec2> loop_points(const MapSnapshot& snap, const std::vector<ChainUse>& loop) {
  std::vector<Vec2> poly;
  for (const ChainUse& u : loop) {
    const auto& pts = snap.chains[u.chain].points;
    if (u.reversed)
      poly.insert(poly.end(), pts.rbegin(), pts.rend() - 1);
    else
      poly.insert(poly.end(), pts.begin(), pts.end() - 1);
  }
  return poly;
}

// Even-odd point-in-polygon over the outer loop and the holes of a face.
struct FaceRegion {
  std::vector<std::vector<Vec2>> loops;
  std::vector<std::vector<SideKind>> kinds;  // kinds[l][i]: the edge from loops[l][i] to the next
  double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;

  bool contains(Vec2 p) const {
    if (p.x < xmin || p.x > xmax || p.y < ymin || p.y > ymax) return false;
    return point_in_loops(loops, p);
  }

  // Distance from p to the nearest boundary edge (of the given kind, or any), and its kind.
  double nearest(Vec2 p, const SideKind* only, SideKind* kind) const {
    double best = 1e300;
    for (std::size_t l = 0; l < loops.size(); ++l) {
      const auto& poly = loops[l];
      for (std::size_t i = 0; i < poly.size(); ++i) {
        if (only && kinds[l][i] != *only) continue;
        const double d = distance_to_segment(p, poly[i], poly[(i + 1) % poly.size()]);
        if (d < best) {
          best = d;
          if (kind) *kind = kinds[l][i];
        }
      }
    }
    return best;
  }
  SideKind nearest_kind(Vec2 p) const {
    SideKind k = SideKind::kBoundary;
    nearest(p, nullptr, &k);
    return k;
  }
  double distance_to_boundary(Vec2 p) const { return nearest(p, nullptr, nullptr); }
  double distance_to_kind(Vec2 p, SideKind k) const { return nearest(p, &k, nullptr); }
};

SideKind side_kind(const std::vector<SegLine>& lines, const Chain& chain) {
  const SegLine& l = lines[chain.line];
  if (l.origin == LineOrigin::kBoundary) return SideKind::kBoundary;
  return l.field == EigenField::kMajor ? SideKind::kMajor : SideKind::kMinor;
}

FaceRegion region_of(const MapSnapshot& snap, const std::vector<SegLine>& lines, const MapFace& f) {
  FaceRegion r;
  const auto add = [&](const std::vector<ChainUse>& loop) {
    r.loops.push_back(loop_points(snap, loop));
    std::vector<SideKind> k;
    for (const ChainUse& u : loop)
      k.insert(k.end(), snap.chains[u.chain].points.size() - 1,
               side_kind(lines, snap.chains[u.chain]));
    r.kinds.push_back(std::move(k));
  };
  add(f.outer);
  for (const auto& h : f.holes) add(h);
  for (const auto& l : r.loops)
    for (const Vec2& p : l)
      r.xmin = std::min(r.xmin, p.x), r.xmax = std::max(r.xmax, p.x),
      r.ymin = std::min(r.ymin, p.y), r.ymax = std::max(r.ymax, p.y);
  return r;
}

// What refinement needs to know of a face.
struct FaceStats {
  double width = 0;                // mean width, 2·area / perimeter
  std::vector<uint32_t> vertices;  // mesh vertices strictly inside
  std::vector<double> min, max;    // per scalar, over the vertices and boundary samples
  Vec2 centroid{0, 0};
};

class Refiner {
 public:
  Refiner(const TensorField2& field, const MeshTensorSource& source,
          const SegmentationParams& params, const TopologyGraph& topo, std::vector<SegLine>& lines,
          PlanarMap& map, SegmentationStats& stats, std::function<void(const std::string&)> say)
      : field_(field),
        source_(source),
        params_(params),
        rp_(params.refine),
        lines_(lines),
        map_(map),
        stats_(stats),
        say_(std::move(say)),
        tracer_(source, topo.degenerate.points, topo.tensorline) {
    const std::size_t n = field.mesh.points.size(), k = rp_.scalars.size();
    values_.assign(k, std::vector<double>(n));
    range_.assign(k, 0.0);
    for (std::size_t s = 0; s < k; ++s) {
      double lo = 1e300, hi = -1e300;
      for (std::size_t i = 0; i < n; ++i) {
        const double v =
            scalar_value(rp_.scalars[s], field.tensors[i], params.relative_shear_constant);
        values_[s][i] = v, lo = std::min(lo, v), hi = std::max(hi, v);
      }
      range_[s] = hi - lo;
    }
    h_ = mean_edge_length(field.mesh);
    min_area_ = rp_.min_area > 0 ? rp_.min_area : 25 * 0.433 * h_ * h_;
    min_width_ = rp_.min_width;  // 0: no limit
  }

  void split_until_stable() {
    const int rounds = std::clamp(rp_.max_iterations, 0, 64);
    const int max_cells = std::clamp(rp_.max_cells, 1, 1'000'000);
    for (int round = 0; round < rounds; ++round) {
      MapSnapshot snap = map_.snapshot();
      const auto stats = face_stats(snap);
      int inside = 0;
      for (const MapFace& f : snap.faces) inside += f.inside_domain;
      if (inside >= max_cells) break;
      say_("split round " + std::to_string(round + 1) + ": " + std::to_string(inside) + " cells");

      struct Plan {
        int face;
        uint32_t seed;
        EigenField field;
      };
      std::vector<Plan> plans;
      for (std::size_t fi = 0; fi < snap.faces.size(); ++fi) {
        if (!snap.faces[fi].inside_domain) continue;
        if (inside + static_cast<int>(plans.size()) >= max_cells) break;
        Plan p{static_cast<int>(fi), 0, EigenField::kMajor};
        if (plan_split(snap.faces[fi], stats[fi], p.seed, p.field)) plans.push_back(p);
      }
      if (plans.empty()) break;
      std::vector<std::vector<Vec2>> traced(plans.size());
      // Each split line is traced by one task into its own slot: thread-count independent.
      tbb::parallel_for(std::size_t{0}, plans.size(), [&](std::size_t i) {
        const FaceRegion region = region_of(snap, lines_, snap.faces[plans[i].face]);
        traced[i] = trace_split(region, plans[i].seed, plans[i].field);
        if (traced[i].empty()) {
          // The preferred field ran into a side of its own field: try the other one.
          plans[i].field = other(plans[i].field);
          traced[i] = trace_split(region, plans[i].seed, plans[i].field);
        }
      });
      std::vector<std::vector<Vec2>> new_lines;
      std::vector<int> ids;
      for (std::size_t i = 0; i < plans.size(); ++i) {
        failed_seeds_.insert(plans[i].seed);  // a seed is tried once, whatever happens
        if (traced[i].size() < 2) {
          ++stats_.failed_splits;
          refused_seeds_.insert(plans[i].seed);
          continue;
        }
        SegLine line;
        line.points = traced[i];
        line.origin = LineOrigin::kRefinement;
        line.field = plans[i].field;
        line.stop = StopReason::kLeftRegion;
        lines_.push_back(line);
        const int id = map_.add_origin(LineOrigin::kRefinement);
        new_lines.push_back(traced[i]);
        ids.push_back(id);
      }
      for (const Plan& p : plans)
        relocate_.insert(stats[p.face].vertices.begin(), stats[p.face].vertices.end());
      const std::size_t before = map_.edge_count();
      map_.insert(new_lines, ids);
      map_.prune();
      stats_.split_rounds = round + 1;
      stats_.splits += static_cast<int>(new_lines.size());
      if (map_.edge_count() == before) break;
    }
  }

  void merge_until_stable() {
    if (!rp_.merge) return;
    say_("merging homogeneous neighbours");
    for (int round = 0; round < std::clamp(rp_.max_merge_rounds, 0, 64); ++round) {
      MapSnapshot snap = map_.snapshot();
      const auto stats = face_stats(snap);
      // Pairs of inside faces separated only by refinement chains.
      std::map<std::pair<int, int>, std::vector<int>> between;
      std::set<std::pair<int, int>> blocked;
      for (std::size_t c = 0; c < snap.chains.size(); ++c) {
        const auto [l, r] = snap.chain_faces[c];
        if (l < 0 || r < 0 || l == r || !snap.faces[l].inside_domain ||
            !snap.faces[r].inside_domain)
          continue;
        const std::pair<int, int> key{std::min(l, r), std::max(l, r)};
        bool refinement_only = true;
        for (int id : snap.chains[c].lines)
          refinement_only &= lines_[id].origin == LineOrigin::kRefinement;
        if (refinement_only)
          between[key].push_back(static_cast<int>(c));
        else
          blocked.insert(key);
      }
      std::vector<bool> used(snap.faces.size(), false);
      std::vector<int> doomed;
      for (const auto& [key, chains] : between) {
        if (blocked.count(key) || used[key.first] || used[key.second]) continue;
        if (!union_is_homogeneous(snap, stats, key.first, key.second)) continue;
        if (!union_keeps_shape(snap, key.first, key.second)) continue;
        used[key.first] = used[key.second] = true;
        doomed.insert(doomed.end(), chains.begin(), chains.end());
        ++stats_.merges;
      }
      if (doomed.empty()) break;
      std::sort(doomed.begin(), doomed.end());
      map_.remove_chains(doomed);
      map_.prune();
    }
  }

  // Keeps `vertex_face_` (mesh vertex → snapshot face) up to date without locating every
  // vertex after every change: a face that was not split is still the same region, so one
  // representative vertex tells where all of its vertices went; only the vertices of faces
  // that were split are located one by one.
  void update_location() {
    const auto& pts = field_.mesh.points;
    if (!located_) {
      vertex_face_ = map_.locate(pts);
      located_ = true;
      return;
    }
    std::map<int, uint32_t> rep;  // old face → its first vertex
    for (uint32_t v = 0; v < vertex_face_.size(); ++v)
      if (vertex_face_[v] >= 0 && !rep.count(vertex_face_[v]) && !relocate_.count(v))
        rep[vertex_face_[v]] = v;
    std::vector<Vec2> queries;
    std::vector<uint32_t> which;
    for (const auto& [f, v] : rep) queries.push_back(pts[v]), which.push_back(v);
    for (uint32_t v : relocate_) queries.push_back(pts[v]), which.push_back(v);
    const std::vector<int> found = map_.locate(queries);
    std::map<int, int> moved;  // old face → new face
    for (std::size_t i = 0; i < rep.size(); ++i) moved[vertex_face_[which[i]]] = found[i];
    for (uint32_t v = 0; v < vertex_face_.size(); ++v)
      if (vertex_face_[v] >= 0 && !relocate_.count(v)) vertex_face_[v] = moved[vertex_face_[v]];
    for (std::size_t i = rep.size(); i < which.size(); ++i) vertex_face_[which[i]] = found[i];
    relocate_.clear();
  }

  std::vector<FaceStats> face_stats(const MapSnapshot& snap) {
    update_location();
    std::vector<FaceStats> out(snap.faces.size());
    const std::size_t k = rp_.scalars.size();
    for (auto& s : out) s.min.assign(k, 1e300), s.max.assign(k, -1e300);
    const std::vector<int>& where = vertex_face_;
    for (uint32_t v = 0; v < where.size(); ++v) {
      if (where[v] < 0) continue;
      FaceStats& s = out[where[v]];
      s.vertices.push_back(v);
      s.centroid = s.centroid + field_.mesh.points[v];
      for (std::size_t j = 0; j < k; ++j)
        s.min[j] = std::min(s.min[j], values_[j][v]), s.max[j] = std::max(s.max[j], values_[j][v]);
    }
    for (std::size_t fi = 0; fi < out.size(); ++fi) {
      FaceStats& s = out[fi];
      if (!s.vertices.empty())
        s.centroid = (1.0 / static_cast<double>(s.vertices.size())) * s.centroid;
      // Boundary samples: thin cells without interior vertices still get a variation.
      const std::vector<Vec2> outer = loop_points(snap, snap.faces[fi].outer);
      double perimeter = 0;
      for (std::size_t i = 0; i < outer.size(); ++i)
        perimeter += length(outer[(i + 1) % outer.size()] - outer[i]);
      s.width = perimeter > 0 ? 2 * snap.faces[fi].area / perimeter : 0;
      for (const Vec2& p : outer) {
        const auto t = source_.sample(p);
        if (!t) continue;
        for (std::size_t j = 0; j < k; ++j) {
          const double v = scalar_value(rp_.scalars[j], *t, params_.relative_shear_constant);
          s.min[j] = std::min(s.min[j], v), s.max[j] = std::max(s.max[j], v);
        }
      }
    }
    return out;
  }

  // The largest variation over the scalars, as a fraction of each one's range.
  double variation(const std::vector<double>& lo, const std::vector<double>& hi,
                   int* which = nullptr) const {
    double worst = 0;
    for (std::size_t j = 0; j < lo.size(); ++j) {
      if (range_[j] <= 0 || hi[j] < lo[j]) continue;
      const double v = (hi[j] - lo[j]) / range_[j];
      if (v > worst) {
        worst = v;
        if (which) *which = static_cast<int>(j);
      }
    }
    return worst;
  }

  const std::set<uint32_t>& refused_seeds() const { return refused_seeds_; }
  double min_area() const { return min_area_; }
  double min_width() const { return min_width_; }

 private:
  const TensorField2& field_;
  const MeshTensorSource& source_;
  const SegmentationParams& params_;
  const RefineParams& rp_;
  std::vector<SegLine>& lines_;
  PlanarMap& map_;
  SegmentationStats& stats_;
  std::function<void(const std::string&)> say_;
  TensorlineTracer tracer_;
  std::vector<std::vector<double>> values_;
  std::vector<double> range_;
  double h_ = 0, min_area_ = 0, min_width_ = 0;
  std::set<uint32_t> failed_seeds_;   // seeds tried (successfully or not): never reused
  std::set<uint32_t> refused_seeds_;  // seeds whose split line was refused
  std::vector<int> vertex_face_;
  bool located_ = false;
  std::set<uint32_t> relocate_;  // vertices of faces split since the last update

  bool plan_split(const MapFace& f, const FaceStats& s, uint32_t& seed, EigenField& field) const {
    if (f.area < min_area_ || s.vertices.size() < 3 || s.width < min_width_) return false;
    int which = 0;
    const bool too_varied = variation(s.min, s.max, &which) > rp_.accuracy;
    const bool too_large = rp_.max_area > 0 && f.area > rp_.max_area;

    // Least-squares gradient of the scalar over the interior vertices, and the long axis.
    double sxx = 0, sxy = 0, syy = 0, sxv = 0, syv = 0, mean_v = 0;
    for (uint32_t v : s.vertices) mean_v += values_[which][v];
    mean_v /= static_cast<double>(s.vertices.size());
    for (uint32_t v : s.vertices) {
      const Vec2 d = field_.mesh.points[v] - s.centroid;
      const double dv = values_[which][v] - mean_v;
      sxx += d.x * d.x, sxy += d.x * d.y, syy += d.y * d.y, sxv += d.x * dv, syv += d.y * dv;
    }
    const double det = sxx * syy - sxy * sxy;
    // Uniformity: the cell's elongation, √(λmax/λmin) of the vertices' second moments.
    const Eigen2 moments = eigen_decompose({sxx, sxy, syy});
    const bool too_elongated = rp_.max_aspect > 0 && moments.lambda2 > 0 &&
                               std::sqrt(moments.lambda1 / moments.lambda2) > rp_.max_aspect;
    if (!too_varied && !too_large && !too_elongated) return false;
    Vec2 across{1, 0};  // the split line should run perpendicular to this
    if (too_varied && det > 0) {
      across = {(syy * sxv - sxy * syv) / det, (sxx * syv - sxy * sxv) / det};  // the gradient
    } else {
      across = moments.major;  // the long axis
    }
    // Seed: for variation, the vertex closest to the mid value (halving the range); for size,
    // the vertex closest to the centroid. Ties go to the lower vertex index.
    const double mid = 0.5 * (s.min[which] + s.max[which]);
    double best = 1e300;
    bool found = false;
    for (uint32_t v : s.vertices) {
      if (failed_seeds_.count(v)) continue;
      const double dist = length(field_.mesh.points[v] - s.centroid);
      const double score = too_varied ? std::abs(values_[which][v] - mid) + 1e-9 * dist : dist;
      if (score < best) best = score, seed = v, found = true;
    }
    if (!found) return false;
    const Eigen2 e = eigen_decompose(field_.tensors[seed]);
    const double lc = length(across);
    if (lc == 0) return false;
    field = std::abs(dot(e.major, across)) <= std::abs(dot(e.minor, across)) ? EigenField::kMajor
                                                                             : EigenField::kMinor;
    return true;
  }

  // Traces both ways from the seed until the line leaves the face; the ends are clipped at the
  // face boundary and pushed a hair beyond it, so that the exact arrangement sees a crossing.
  // A split must run from sides of the other field (or the boundary) to such sides: a line
  // that leaves through a side of its own field has converged onto it and would cut a lens,
  // not a quad, so the split is refused (empty result). A line that stops inside the face
  // for another reason is refused too.
  std::vector<Vec2> trace_split(const FaceRegion& region, uint32_t seed, EigenField field) const {
    const Vec2 p = field_.mesh.points[seed];
    const Eigen2 e = eigen_decompose(field_.tensors[seed]);
    const Vec2 dir = field == EigenField::kMajor ? e.major : e.minor;
    const auto inside = [&](Vec2 q) { return region.contains(q); };
    auto half = [&](Vec2 d) {
      Tensorline l = tracer_.trace(p, d, field, -1, inside);
      if (l.stop == StopReason::kBoundary && l.points.size() >= 2) {
        // Clipped at the domain boundary, a hair inside: push it across.
        const Vec2 a = l.points[l.points.size() - 2], b = l.points.back();
        const double len = length(b - a);
        if (len > 0) l.points.back() = b + (1e-6 * h_ / len) * (b - a);
        l.stop = StopReason::kLeftRegion;
      } else if (l.stop == StopReason::kLeftRegion && l.points.size() >= 2) {
        const Vec2 a = l.points[l.points.size() - 2], b = l.points.back();
        double lo = 0, hi = 1;
        for (int k = 0; k < 60; ++k) {
          const double m = 0.5 * (lo + hi);
          (inside(a + m * (b - a)) ? lo : hi) = m;
        }
        const Vec2 ab = b - a;
        const double len = length(ab);
        l.points.back() = a + hi * ab + (len > 0 ? (1e-6 * h_ / len) : 0.0) * ab;
      }
      return l;
    };
    const Tensorline fwd = half(dir), back = half(-1.0 * dir);
    const SideKind own = field == EigenField::kMajor ? SideKind::kMajor : SideKind::kMinor;
    for (const Tensorline* l : {&fwd, &back}) {
      if (l->stop == StopReason::kDegeneratePoint) {
        // Fine when the point is a corner of this face; otherwise the line ends inside it.
        if (region.distance_to_boundary(l->points.back()) > 1e-9 * h_) return {};
        continue;
      }
      if (l->stop != StopReason::kLeftRegion || region.nearest_kind(l->points.back()) == own)
        return {};
      // A line squeezed against a side of its own field would cut a sliver: refuse it.
      for (std::size_t i = 1; i + 1 < l->points.size(); ++i)
        if (region.distance_to_kind(l->points[i], own) < 0.25 * h_) return {};
    }
    std::vector<Vec2> line(back.points.rbegin(), back.points.rend());
    line.insert(line.end(), fwd.points.begin() + 1, fwd.points.end());
    return line;
  }

  int count_sides(const MapSnapshot& snap, const std::vector<ChainUse>& loop) const {
    const std::size_t n = loop.size();
    int sides = 0;
    for (std::size_t i = 0; i < n; ++i)
      sides += side_kind(lines_, snap.chains[loop[i].chain]) !=
               side_kind(lines_, snap.chains[loop[(i + n - 1) % n].chain]);
    return std::max(sides, 1);
  }

  // Merging must not make a worse shape: the union may have no more sides than the larger of
  // the two cells (two quads merge only into a quad), and the shared chains must form one
  // run (else the union would enclose a hole).
  bool union_keeps_shape(const MapSnapshot& snap, int a, int b) const {
    const auto& la = snap.faces[a].outer;
    const auto& lb = snap.faces[b].outer;
    if (!snap.faces[a].holes.empty() || !snap.faces[b].holes.empty()) return false;
    const auto shared = [&](const ChainUse& u) {
      const auto [l, r] = snap.chain_faces[u.chain];
      return (l == a && r == b) || (l == b && r == a);
    };
    // The run of shared uses in a loop: where it starts and how long it is (−1: not one run).
    const auto run = [&](const std::vector<ChainUse>& loop, std::size_t& after) {
      const std::size_t n = loop.size();
      int starts = 0;
      for (std::size_t i = 0; i < n; ++i)
        if (!shared(loop[i]) && shared(loop[(i + n - 1) % n])) ++starts, after = i;
      return starts == 1;
    };
    std::size_t after_a = 0, after_b = 0;
    if (!run(la, after_a) || !run(lb, after_b)) return false;
    std::vector<ChainUse> joined;
    for (std::size_t k = 0; k < la.size() && !shared(la[(after_a + k) % la.size()]); ++k)
      joined.push_back(la[(after_a + k) % la.size()]);
    for (std::size_t k = 0; k < lb.size() && !shared(lb[(after_b + k) % lb.size()]); ++k)
      joined.push_back(lb[(after_b + k) % lb.size()]);
    return count_sides(snap, joined) <= std::max(count_sides(snap, la), count_sides(snap, lb));
  }

  bool union_is_homogeneous(const MapSnapshot& snap, const std::vector<FaceStats>& stats, int a,
                            int b) const {
    std::vector<double> lo = stats[a].min, hi = stats[a].max;
    for (std::size_t j = 0; j < lo.size(); ++j)
      lo[j] = std::min(lo[j], stats[b].min[j]), hi[j] = std::max(hi[j], stats[b].max[j]);
    if (variation(lo, hi) > rp_.accuracy) return false;
    if (rp_.max_area > 0 && snap.faces[a].area + snap.faces[b].area > rp_.max_area) return false;
    if (rp_.max_aspect > 0) {
      // The union must not be more elongated than a split would allow.
      Vec2 c{0, 0};
      std::size_t n = 0;
      for (int f : {a, b})
        for (uint32_t v : stats[f].vertices) c = c + field_.mesh.points[v], ++n;
      if (n < 3) return false;
      c = (1.0 / static_cast<double>(n)) * c;
      double sxx = 0, sxy = 0, syy = 0;
      for (int f : {a, b})
        for (uint32_t v : stats[f].vertices) {
          const Vec2 d = field_.mesh.points[v] - c;
          sxx += d.x * d.x, sxy += d.x * d.y, syy += d.y * d.y;
        }
      const Eigen2 m = eigen_decompose({sxx, sxy, syy});
      if (!(m.lambda2 > 0) || std::sqrt(m.lambda1 / m.lambda2) > rp_.max_aspect) return false;
    }
    return true;
  }
};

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
  validate_relative_shear_constant(p.relative_shear_constant, "relative_shear_constant");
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

Segmentation segment_field(const TensorField2& field, const SegmentationParams& params,
                           const SegmentationProgress& progress) {
  const auto say = [&](const std::string& what) {
    if (progress) progress(what);
  };
  validate(params);
  const auto t0 = Clock::now();
  Segmentation seg;
  const MeshTensorSource source(field);
  SegmentationParams p = params;
  p.topology.tensorline.relative_shear_constant = params.relative_shear_constant;
  say("degenerate points and separatrices");
  const TopologyGraph topology = compute_topology(field, source, p.topology);
  seg.degenerate = topology.degenerate;
  seg.tensorline = topology.tensorline;
  seg.duplicate_separatrices = topology.duplicates_dropped;
  seg.joined_separatrices = topology.joined;
  seg.stats.seconds_topology = since(t0);

  // Lines: the boundary loops first, then the separatrices.
  const auto t1 = Clock::now();
  const double h = mean_edge_length(field.mesh);
  for (const BoundaryLoop& loop : topology.boundary) {
    SegLine l;
    l.origin = LineOrigin::kBoundary;
    for (uint32_t v : loop.vertices) l.points.push_back(field.mesh.points[v]);
    l.points.push_back(field.mesh.points[loop.vertices.front()]);
    seg.lines.push_back(std::move(l));
  }
  for (const Separatrix& s : topology.separatrices) {
    SegLine l;
    l.origin = LineOrigin::kSeparatrix;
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
    seg.lines.push_back(std::move(l));
  }
  std::vector<LineOrigin> origins;
  std::vector<std::vector<Vec2>> polylines;
  std::vector<int> ids;
  for (std::size_t i = 0; i < seg.lines.size(); ++i) {
    origins.push_back(seg.lines[i].origin);
    polylines.push_back(seg.lines[i].points);
    ids.push_back(static_cast<int>(i));
  }
  say("arrangement");
  PlanarMap map(origins);
  map.insert(polylines, ids);
  map.prune();
  seg.stats.seconds_arrangement = since(t1);

  const auto t2 = Clock::now();
  Refiner refiner(field, source, p, topology, seg.lines, map, seg.stats, say);
  refiner.split_until_stable();
  refiner.merge_until_stable();
  seg.stats.min_area = refiner.min_area();
  seg.stats.min_width = refiner.min_width();
  seg.stats.seconds_refine = since(t2);

  // The final cells.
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
          region.distance_to_boundary(degenerate_positions[d]) <= seg.tensorline.snap_radius)
        cell.degenerate_points.push_back(static_cast<int>(d));
    bool on_boundary = false;
    for (const CellSide& s : cell.sides) on_boundary |= s.kind == SideKind::kBoundary;
    bool alternating = cell.sides.size() == 4;
    for (std::size_t i = 0; alternating && i < 4; ++i)
      alternating = cell.sides[i].kind != SideKind::kBoundary &&
                    cell.sides[i].kind != cell.sides[(i + 1) % 4].kind;
    if (!cell.degenerate_points.empty())
      cell.cls = CellClass::kDegenerate;
    else if (on_boundary)
      cell.cls = CellClass::kBoundary;
    else if (alternating && cell.holes.empty())
      cell.cls = CellClass::kQuad;
    else
      cell.cls = CellClass::kOther;
    seg.cells.push_back(std::move(cell));
  }
  seg.stats.seconds_total = since(t0);
  return seg;
}

}  // namespace tl
