#include "segmentation/refiner.h"

#include <tbb/parallel_for.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <initializer_list>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <tuple>
#include "core/bisect.h"
#include "core/error.h"
#include "field/eigen2.h"
#include "field/geometry2.h"
#include "field/invariants.h"
#include "field/mesh_metrics.h"
#include "segmentation/map_faces.h"
#include "segmentation/planar_map.h"
#include "segmentation/uncut_regions.h"

namespace tl {
namespace {

// The second moments Σ d dᵀ (d = p − centre) of the mesh vertices of several sets, in order, as
// a symmetric tensor (xx, xy, yy): its eigenvectors are the long and short axes of the points.
SymTensor2 second_moments(const std::vector<Vec2>& points,
                          std::initializer_list<const std::vector<uint32_t>*> sets, Vec2 centre) {
  double sxx = 0, sxy = 0, syy = 0;
  for (const std::vector<uint32_t>* set : sets)
    for (uint32_t v : *set) {
      const Vec2 d = points[v] - centre;
      sxx += d.x * d.x, sxy += d.x * d.y, syy += d.y * d.y;
    }
  return {sxx, sxy, syy};
}

// A cell's elongation: √(λmax/λmin) of its vertices' second moments.
double elongation(const Eigen2& moments) {
  return std::sqrt(moments.lambda1 / moments.lambda2);
}

}  // namespace

Refiner::Refiner(const TensorField2& field, const MeshTensorSource& source,
                 const SegmentationParams& params, const TopologyGraph& topo,
                 std::vector<SegLine>& lines, PlanarMap& map, SegmentationStats& stats,
                 std::function<void(const std::string&)> say)
    : field_(field),
      source_(source),
      params_(params),
      rp_(params.refine),
      shear_constant_(params.topology.tensorline.relative_shear_constant),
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
      const double v = scalar_value(rp_.scalars[s], field.tensors[i], shear_constant_);
      values_[s][i] = v, lo = std::min(lo, v), hi = std::max(hi, v);
    }
    // A pure number (τ_R) varies against its range over the field; a stress against the
    // field's scale, λ_ref (the field here is scaled: λ_ref is 1), so that one singular load
    // does not make the rest of the field look homogeneous.
    range_[s] = stress_power(rp_.scalars[s]) == 0 ? hi - lo : 1.0;
  }
  h_ = mean_edge_length(field.mesh);
  const Box2 box = bounding_box(field.mesh.points);
  domain_width_ = box.longer_side();
  // Spacing in terms of the domain's mean side, not its longer one: a 10:1 beam gets room for
  // cells across its depth, which d_sep = 2.5 % of its length (a quarter of the depth) refused.
  domain_size_ = box.mean_side();
  edges_ = mesh_edges(field.mesh);
  separation_ = rp_.min_separation * domain_size_;
  sliver_width_ = rp_.sliver_width * domain_size_;
  // By default a cell smaller than 25 mesh triangles is not split: 0.433 ≈ √3/4, the area of an
  // equilateral triangle of side 1, so this is 25 triangles of the mean edge length h (kept as
  // first tuned, rounded: the regression counts of docs/segmentation.md rest on it).
  min_area_ = rp_.min_area > 0 ? rp_.min_area : 25 * 0.433 * h_ * h_;
  min_width_ = rp_.min_width;  // 0: no limit
}

void Refiner::split_until_stable() {
  const int rounds = std::clamp(rp_.max_iterations, 0, 64);
  const int max_cells = std::clamp(rp_.max_cells, 1, 1'000'000);
  for (int round = 0; round < rounds; ++round) {
    MapSnapshot snap = map_.snapshot();
    const auto stats = face_stats(snap);
    int inside = 0;
    for (const MapFace& f : snap.faces) inside += f.inside_domain;
    if (inside >= max_cells) break;
    say_("split round " + std::to_string(round + 1) + ": " + std::to_string(inside) + " cells");

    std::vector<SplitPlan> plans;
    for (std::size_t fi = 0; fi < snap.faces.size(); ++fi) {
      if (!snap.faces[fi].inside_domain) continue;
      if (inside + static_cast<int>(plans.size()) >= max_cells) break;
      if (auto plan = plan_split(snap, static_cast<int>(fi), stats[fi])) plans.push_back(*plan);
    }
    if (plans.empty()) break;
    // In the order of their seeds, not of the arrangement's face numbers: those follow the
    // lines' coordinates into CGAL, and a rounding of the field must not reorder the lines.
    std::sort(plans.begin(), plans.end(),
              [](const SplitPlan& a, const SplitPlan& b) { return a.seed < b.seed; });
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
      tried_seeds_.insert(plans[i].seed);  // a seed is tried once, whatever happens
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
    for (const SplitPlan& p : plans)
      for (uint32_t v : stats[p.face].vertices) relocate_[v] = 1;
    const std::size_t before = map_.edge_count();
    map_.insert(new_lines, ids);
    map_.prune();
    stats_.split_rounds = round + 1;
    stats_.splits += static_cast<int>(new_lines.size());
    // A round whose every line was refused still tries new seeds in the next one.
    if (map_.edge_count() == before && new_lines.size() == plans.size()) break;
  }
}

void Refiner::merge_until_stable() {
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
      if (l < 0 || r < 0 || l == r || !snap.faces[l].inside_domain || !snap.faces[r].inside_domain)
        continue;
      const std::pair<int, int> key{std::min(l, r), std::max(l, r)};
      // A centre's spokes (refinement lines from a degenerate point) stay: its sectors are the
      // structure around it, whatever the scalars say.
      bool refinement_only = true;
      for (int id : snap.chains[c].lines)
        refinement_only &= lines_[id].origin == LineOrigin::kRefinement && lines_[id].from < 0;
      if (refinement_only)
        between[key].push_back(static_cast<int>(c));
      else
        blocked.insert(key);
    }
    // Pairs in the order of their faces' lowest mesh vertices (faces without one last, by
    // number): a name for a face that does not depend on how the arrangement numbered it.
    const auto name = [&](int f) {
      return stats[f].vertices.empty() ? std::pair<uint32_t, int>{UINT32_MAX, f}
                                       : std::pair<uint32_t, int>{stats[f].vertices.front(), 0};
    };
    std::vector<std::pair<std::pair<int, int>, const std::vector<int>*>> pairs;
    for (const auto& [key, chains] : between) pairs.push_back({key, &chains});
    // By value: std::minmax of two temporaries would return references to them.
    const auto order = [&](const std::pair<int, int>& faces) {
      const auto a = name(faces.first), b = name(faces.second);
      return a < b ? std::make_pair(a, b) : std::make_pair(b, a);
    };
    std::sort(pairs.begin(), pairs.end(),
              [&](const auto& x, const auto& y) { return order(x.first) < order(y.first); });
    std::vector<bool> used(snap.faces.size(), false);
    std::vector<int> doomed;
    for (const auto& [key, chain_list] : pairs) {
      const std::vector<int>& chains = *chain_list;
      if (blocked.count(key) || used[key.first] || used[key.second]) continue;
      const bool sliver = std::min(stats[key.first].width, stats[key.second].width) < sliver_width_;
      if (!sliver && !union_is_homogeneous(snap, stats, key.first, key.second)) continue;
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

// Keeps `vertex_face_` (mesh vertex → snapshot face) up to date without an exact query per
// vertex after every change: a face that was not split is still the same region, so one
// representative vertex tells where all of its vertices went; the vertices of faces that
// were split (all of them, the first time) are grouped into regions no line cuts
// (uncut_regions.h), and one vertex per region is located. The exact arrangement answers every
// query, so the faces are the ones a query per vertex would give.
void Refiner::update_location() {
  const auto& pts = field_.mesh.points;
  const std::size_t n = pts.size();
  if (!located_) {
    vertex_face_.assign(n, 0);  // one group: no line has been seen yet
    relocate_.assign(n, 1);
    located_ = true;
  }
  int old_faces = 0;
  for (int f : vertex_face_) old_faces = std::max(old_faces, f + 1);
  std::vector<uint32_t> rep(static_cast<std::size_t>(old_faces), UncutRegions::kNotMember);
  for (uint32_t v = 0; v < n; ++v)
    if (vertex_face_[v] >= 0 && !relocate_[v] && rep[vertex_face_[v]] == UncutRegions::kNotMember)
      rep[vertex_face_[v]] = v;
  std::vector<Vec2> queries;
  for (uint32_t v : rep)
    if (v != UncutRegions::kNotMember) queries.push_back(pts[v]);
  const std::size_t unsplit = queries.size();
  UncutRegions regions;
  if (std::find(relocate_.begin(), relocate_.end(), 1) != relocate_.end()) {
    regions =
        uncut_regions(pts, edges_, relocate_, vertex_face_, map_.segments(), 1e-9 * domain_width_);
    for (uint32_t v : regions.representatives) queries.push_back(pts[v]);
  }
  const std::vector<int> found = map_.locate(queries);
  std::vector<int> moved(static_cast<std::size_t>(old_faces), -1);  // old face → new face
  for (std::size_t f = 0, i = 0; f < rep.size(); ++f)
    if (rep[f] != UncutRegions::kNotMember) moved[f] = found[i++];
  const auto& reps = regions.representatives;
  for (uint32_t v = 0; v < n; ++v) {
    if (relocate_[v]) {
      const auto at = std::lower_bound(reps.begin(), reps.end(), regions.region[v]);
      vertex_face_[v] = found[unsplit + static_cast<std::size_t>(at - reps.begin())];
    } else if (vertex_face_[v] >= 0) {
      vertex_face_[v] = moved[vertex_face_[v]];
    }
  }
  std::fill(relocate_.begin(), relocate_.end(), 0);
}

std::vector<FaceStats> Refiner::face_stats(const MapSnapshot& snap) {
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
    double perimeter = 0, twice_area = 0;
    Vec2 moment{0, 0};
    for (std::size_t i = 0; i < outer.size(); ++i) {
      const Vec2 a = outer[i], b = outer[(i + 1) % outer.size()];
      perimeter += length(b - a);
      twice_area += cross(a, b), moment = moment + cross(a, b) * (a + b);
    }
    s.area_centroid = twice_area != 0 ? (1.0 / (3 * twice_area)) * moment : s.centroid;
    s.width = perimeter > 0 ? 2 * snap.faces[fi].area / perimeter : 0;
    for (const Vec2& p : outer) {
      const auto t = source_.sample(p);
      if (!t) continue;
      for (std::size_t j = 0; j < k; ++j) {
        const double v = scalar_value(rp_.scalars[j], *t, shear_constant_);
        s.min[j] = std::min(s.min[j], v), s.max[j] = std::max(s.max[j], v);
      }
    }
  }
  return out;
}

double Refiner::variation(const std::vector<double>& lo, const std::vector<double>& hi,
                          int* which) const {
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

// A plan for face `face` when it needs a split (too varied, too large or too elongated) and
// has a seed with room for one; none otherwise. A face that needs a split but has no untried
// vertex d_sep inside it has its vertices refused, as if a split from each had been refused.
std::optional<Refiner::SplitPlan> Refiner::plan_split(const MapSnapshot& snap, int face,
                                                      const FaceStats& s) {
  const MapFace& f = snap.faces[face];
  if (f.area < min_area_ || s.vertices.size() < 3 || s.width < min_width_) return std::nullopt;
  int which = 0;
  const bool too_varied = variation(s.min, s.max, &which) > rp_.accuracy;
  const bool too_large = rp_.max_area > 0 && f.area > rp_.max_area;

  // Least-squares gradient of the scalar over the interior vertices, and the long axis.
  double sxv = 0, syv = 0, mean_v = 0;
  for (uint32_t v : s.vertices) mean_v += values_[which][v];
  mean_v /= static_cast<double>(s.vertices.size());
  for (uint32_t v : s.vertices) {
    const Vec2 d = field_.mesh.points[v] - s.centroid;
    const double dv = values_[which][v] - mean_v;
    sxv += d.x * dv, syv += d.y * dv;
  }
  const SymTensor2 m = second_moments(field_.mesh.points, {&s.vertices}, s.centroid);
  const double det = m.xx * m.yy - m.xy * m.xy;
  const Eigen2 moments = eigen_decompose(m);  // uniformity: the cell's elongation
  const bool too_elongated =
      rp_.max_aspect > 0 && moments.lambda2 > 0 && elongation(moments) > rp_.max_aspect;
  if (!too_varied && !too_large && !too_elongated) return std::nullopt;
  // The split line should run perpendicular to `across`: the gradient, else the long axis.
  const Vec2 across = too_varied && det > 0
                          ? Vec2{(m.yy * sxv - m.xy * syv) / det, (m.xx * syv - m.xy * sxv) / det}
                          : moments.major;
  // Seed: for variation, a vertex near the mid value (halving the range), the one closest to
  // the centroid among those equally near; for size, the vertex closest to the centroid. Ties
  // go to the lower vertex index.
  // The line's field: the one whose eigenvector at the seed is most nearly perpendicular to
  // `across`. A seed closer than d_sep to a side of that field could only start a line that
  // the separation test refuses: candidates are taken best first until one has room.
  if (length(across) == 0) return std::nullopt;
  const auto field_at = [&](uint32_t v) {
    const Eigen2 e = eigen_decompose(field_.tensors[v]);
    return std::abs(dot(e.major, across)) <= std::abs(dot(e.minor, across)) ? EigenField::kMajor
                                                                            : EigenField::kMinor;
  };
  // Values within a band of 2 % of the cell's own variation count as equally close to the
  // mid value, and the one nearest the centroid wins, distances in steps of h/20 and then the
  // lower index: ranking by the exact value and distance would let rounding choose between
  // near-equal vertices (in a symmetric field, between exact mirror images), and one different
  // seed changes every cell after it. The centroid is the polygon's, which moves with the
  // lines only as much as they move (the vertices' mean jumps when one vertex on a line
  // changes sides).
  const double mid = 0.5 * (s.min[which] + s.max[which]);
  const double band = 0.02 * (s.max[which] - s.min[which]);
  struct Candidate {
    double band, dist;
    uint32_t vertex;
    bool operator>(const Candidate& o) const {
      return std::tie(band, dist, vertex) > std::tie(o.band, o.dist, o.vertex);
    }
  };
  std::vector<Candidate> candidates;
  for (uint32_t v : s.vertices) {
    if (tried_seeds_.count(v)) continue;
    const double dist = std::floor(length(field_.mesh.points[v] - s.area_centroid) / (0.05 * h_));
    const double off = std::abs(values_[which][v] - mid);
    candidates.push_back({too_varied && band > 0 ? std::floor(off / band) : 0.0, dist, v});
  }
  // Best first, as a sort would give them (the keys are distinct), but only as far as needed:
  // the first candidate has room as a rule, and a face holds thousands of vertices.
  std::make_heap(candidates.begin(), candidates.end(), std::greater<>());
  std::optional<FaceRegion> region;
  for (auto end = candidates.end(); end != candidates.begin(); --end) {
    std::pop_heap(candidates.begin(), end, std::greater<>());
    const Candidate& c = *(end - 1);
    const uint32_t v = c.vertex;
    const EigenField fv = field_at(v);
    if (separation_ > 0) {
      if (!region) region = region_of(snap, lines_, f);
      const SideKind own = fv == EigenField::kMajor ? SideKind::kMajor : SideKind::kMinor;
      if (region->kind_within(field_.mesh.points[v], own, separation_)) continue;
    }
    return SplitPlan{face, v, fv};
  }
  if (!candidates.empty()) refused_seeds_.insert(s.vertices.begin(), s.vertices.end());
  return std::nullopt;
}

// Traces both ways from the seed until the line leaves the face; the ends are clipped at the
// face boundary and pushed a hair beyond it, so that the exact arrangement sees a crossing.
// A split must run from sides of the other field (or the boundary) to such sides: a line
// that leaves through a side of its own field has converged onto it and would cut a lens,
// not a quad, so the split is refused (empty result). A line that stops inside the face
// for another reason is refused too.
std::vector<Vec2> Refiner::trace_split(const FaceRegion& region, uint32_t seed,
                                       EigenField field) const {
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
      const double hi = bisect(
                            0, 1, [&](double m) { return inside(a + m * (b - a)); }, 60)
                            .hi;
      const Vec2 ab = b - a;
      const double len = length(ab);
      l.points.back() = a + hi * ab + (len > 0 ? (1e-6 * h_ / len) : 0.0) * ab;
    }
    return l;
  };
  const Tensorline fwd = half(dir), back = half(-1.0 * dir);
  const SideKind own = field == EigenField::kMajor ? SideKind::kMajor : SideKind::kMinor;
  // A line squeezed against a side of its own field would cut a sliver: refuse it. Lines
  // keep d_sep from every side of their own field (evenly spaced lines), all the way — also
  // into a degenerate point, so that no fan of thin sectors converges on one.
  const double keep = std::max(0.25 * h_, separation_);
  for (const Tensorline* l : {&fwd, &back}) {
    const bool at_point = l->stop == StopReason::kDegeneratePoint;
    if (at_point) {
      // Fine when the point is a corner of this face; otherwise the line ends inside it.
      if (region.distance_to_boundary(l->points.back()) > 1e-9 * h_) return {};
    } else if (l->stop != StopReason::kLeftRegion || region.nearest_kind(l->points.back()) == own) {
      return {};
    }
    const std::size_t end = l->points.size() - (at_point ? 1 : 0);
    for (std::size_t i = 1; i < end; ++i)
      if (region.kind_within(l->points[i], own, keep)) return {};
  }
  std::vector<Vec2> line(back.points.rbegin(), back.points.rend());
  line.insert(line.end(), fwd.points.begin() + 1, fwd.points.end());
  return line;
}

int Refiner::count_sides(const MapSnapshot& snap, const std::vector<ChainUse>& loop) const {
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
bool Refiner::union_keeps_shape(const MapSnapshot& snap, int a, int b) const {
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

bool Refiner::union_is_homogeneous(const MapSnapshot& snap, const std::vector<FaceStats>& stats,
                                   int a, int b) const {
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
    const Eigen2 m = eigen_decompose(
        second_moments(field_.mesh.points, {&stats[a].vertices, &stats[b].vertices}, c));
    if (!(m.lambda2 > 0) || elongation(m) > rp_.max_aspect) return false;
  }
  return true;
}

}  // namespace tl
