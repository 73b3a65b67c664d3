// The only translation unit that sees CGAL's arrangement. Exact predicates and constructions
// (Epeck): crossings are never missed and no sliver appears from rounding; coordinates leave
// as doubles.
#include "segmentation/planar_map.h"

#include <CGAL/Arr_batched_point_location.h>
#include <CGAL/Arr_consolidated_curve_data_traits_2.h>
#include <CGAL/Arr_extended_dcel.h>
#include <CGAL/Arr_segment_traits_2.h>
#include <CGAL/Arrangement_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include <algorithm>
#include <map>
#include <queue>

namespace tl {
namespace {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using SegmentTraits = CGAL::Arr_segment_traits_2<Kernel>;
using Traits = CGAL::Arr_consolidated_curve_data_traits_2<SegmentTraits, int>;
// Faces carry their snapshot index; halfedges their chain (and direction along it).
using Dcel = CGAL::Arr_extended_dcel<Traits, int, std::pair<int, bool>, int>;
using Arrangement = CGAL::Arrangement_2<Traits, Dcel>;
using Point = Kernel::Point_2;
using Segment = Kernel::Segment_2;

Vec2 to_vec(const Point& p) {
  return {CGAL::to_double(p.x()), CGAL::to_double(p.y())};
}

}  // namespace

struct PlanarMap::Impl {
  std::vector<LineOrigin> origins;
  Arrangement arr;
  std::vector<Arrangement::Face_handle> faces;  // of the last snapshot

  int primary_line(const Arrangement::Halfedge_const_handle& he) const {
    int best = -1;
    auto rank = [&](int id) {
      switch (origins[id]) {
        case LineOrigin::kBoundary:
          return 0;
        case LineOrigin::kSeparatrix:
          return 1;
        default:
          return 2;
      }
    };
    for (auto it = he->curve().data().begin(); it != he->curve().data().end(); ++it) {
      const int id = *it;
      if (best < 0 || rank(id) < rank(best) || (rank(id) == rank(best) && id < best)) best = id;
    }
    return best;
  }
  bool has_boundary(const Arrangement::Halfedge_const_handle& he) const {
    for (auto it = he->curve().data().begin(); it != he->curve().data().end(); ++it)
      if (origins[*it] == LineOrigin::kBoundary) return true;
    return false;
  }
  std::vector<int> line_set(const Arrangement::Halfedge_const_handle& he) const {
    std::vector<int> ids(he->curve().data().begin(), he->curve().data().end());
    std::sort(ids.begin(), ids.end());
    return ids;
  }

  // The steps of snapshot(), in order.
  void number_chains(MapSnapshot& snap);
  std::vector<int> classify_faces();  // per bounded face: 1 inside the domain, 0 outside
  void describe_faces(const std::vector<int>& inside, MapSnapshot& snap);
};

PlanarMap::PlanarMap(std::vector<LineOrigin> line_origins) : impl_(std::make_unique<Impl>()) {
  impl_->origins = std::move(line_origins);
}
PlanarMap::~PlanarMap() = default;

int PlanarMap::add_origin(LineOrigin origin) {
  impl_->origins.push_back(origin);
  return static_cast<int>(impl_->origins.size()) - 1;
}

std::size_t PlanarMap::edge_count() const {
  return impl_->arr.number_of_edges();
}

void PlanarMap::insert(const std::vector<std::vector<Vec2>>& lines,
                       const std::vector<int>& line_ids) {
  std::vector<Traits::Curve_2> curves;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const auto& pts = lines[i];
    for (std::size_t k = 0; k + 1 < pts.size(); ++k) {
      if (pts[k].x == pts[k + 1].x && pts[k].y == pts[k + 1].y) continue;
      curves.emplace_back(Segment(Point(pts[k].x, pts[k].y), Point(pts[k + 1].x, pts[k + 1].y)),
                          line_ids[i]);
    }
  }
  // Aggregated insertion: one sweep over the new curves and the existing edges.
  CGAL::insert(impl_->arr, curves.begin(), curves.end());
}

int PlanarMap::prune() {
  int removed = 0;
  bool again = true;
  while (again) {
    again = false;
    std::vector<Arrangement::Halfedge_handle> doomed;
    for (auto e = impl_->arr.edges_begin(); e != impl_->arr.edges_end(); ++e)
      if (e->face() == e->twin()->face()) doomed.push_back(e);
    for (auto& e : doomed) impl_->arr.remove_edge(e);
    removed += static_cast<int>(doomed.size());
    again = !doomed.empty();
  }
  return removed;
}

void PlanarMap::remove_chains(const std::vector<int>& chains) {
  std::vector<Arrangement::Halfedge_handle> doomed;
  for (auto e = impl_->arr.edges_begin(); e != impl_->arr.edges_end(); ++e)
    if (std::binary_search(chains.begin(), chains.end(), e->data().first)) doomed.push_back(e);
  for (auto& e : doomed) impl_->arr.remove_edge(e);
}

// Chains: the arrangement's edges joined into runs between nodes; each halfedge gets its chain
// and whether it runs against it.
void PlanarMap::Impl::number_chains(MapSnapshot& snap) {
  for (auto he = arr.halfedges_begin(); he != arr.halfedges_end(); ++he) he->set_data({-1, false});

  // A node ends chains: degree ≠ 2, or the two edges carry different lines.
  const auto is_node = [&](Arrangement::Vertex_const_handle v) {
    if (v->degree() != 2) return true;
    auto c = v->incident_halfedges();
    const auto a = line_set(c);
    ++c;
    return a != line_set(c);
  };
  const auto add_chain = [&](Arrangement::Halfedge_handle first) {
    // Walks from first->source() forward until a node (or back to the start on a loop).
    const int id = static_cast<int>(snap.chains.size());
    Chain chain;
    chain.line = primary_line(first);
    chain.lines = line_set(first);
    chain.points.push_back(to_vec(first->source()->point()));
    Arrangement::Halfedge_handle he = first;
    while (true) {
      he->set_data({id, false});
      he->twin()->set_data({id, true});
      chain.points.push_back(to_vec(he->target()->point()));
      if (he->target() == first->source() || is_node(he->target())) break;
      // The other edge at this degree-2 vertex, leaving it.
      Arrangement::Halfedge_handle next = he->next();
      if (next == he->twin()) break;
      he = next;
    }
    snap.chains.push_back(std::move(chain));
    snap.chain_degrees.push_back(
        {static_cast<int>(first->source()->degree()), static_cast<int>(he->target()->degree())});
  };
  for (auto v = arr.vertices_begin(); v != arr.vertices_end(); ++v) {
    if (!is_node(v)) continue;
    auto c = v->incident_halfedges(), end = c;
    do {
      Arrangement::Halfedge_handle out = c->twin();  // leaves v
      if (out->data().first < 0) add_chain(out);
      ++c;
    } while (c != end);
  }
  // Closed loops without any node: start at their lexicographically smallest vertex.
  for (auto he = arr.halfedges_begin(); he != arr.halfedges_end(); ++he) {
    if (he->data().first >= 0) continue;
    Arrangement::Halfedge_handle start = he, walk = he;
    do {
      if (CGAL::compare_xy(walk->source()->point(), start->source()->point()) == CGAL::SMALLER)
        start = walk;
      walk = walk->next();
    } while (walk != he);
    add_chain(start);
  }
}

std::vector<int> PlanarMap::Impl::classify_faces() {
  // Faces: number the bounded ones; inside/outside by crossing boundary edges from the
  // unbounded face (breadth first, so the answer is exact and needs no geometry).
  faces.clear();
  for (auto f = arr.faces_begin(); f != arr.faces_end(); ++f) {
    f->set_data(-1);
    if (f->is_unbounded()) continue;
    f->set_data(static_cast<int>(faces.size()));
    faces.push_back(f);
  }
  std::vector<int> state(faces.size(), -1);  // 1 inside, 0 outside
  std::queue<std::pair<Arrangement::Face_handle, bool>> todo;
  todo.push({arr.unbounded_face(), false});
  const auto visit_ccb = [&](Arrangement::Ccb_halfedge_circulator c, bool inside) {
    auto end = c;
    do {
      Arrangement::Face_handle other = c->twin()->face();
      const bool next_inside = has_boundary(c) ? !inside : inside;
      if (!other->is_unbounded() && state[other->data()] < 0) {
        state[other->data()] = next_inside ? 1 : 0;
        todo.push({other, next_inside});
      }
      ++c;
    } while (c != end);
  };
  while (!todo.empty()) {
    auto [f, inside] = todo.front();
    todo.pop();
    if (!f->is_unbounded()) visit_ccb(f->outer_ccb(), inside);
    for (auto h = f->inner_ccbs_begin(); h != f->inner_ccbs_end(); ++h) visit_ccb(*h, inside);
  }
  return state;
}

// Per bounded face its loops of chain uses, its area and whether it is inside the domain; per
// chain the faces on its two sides.
void PlanarMap::Impl::describe_faces(const std::vector<int>& state, MapSnapshot& snap) {
  snap.faces.resize(faces.size());
  const auto loop_of = [&](Arrangement::Ccb_halfedge_circulator c, double& area2) {
    std::vector<ChainUse> uses;
    auto end = c;
    do {
      const auto [chain, reversed] = c->data();
      if (uses.empty() || uses.back().chain != static_cast<uint32_t>(chain) ||
          uses.back().reversed != reversed)
        uses.push_back({static_cast<uint32_t>(chain), reversed});
      const Vec2 a = to_vec(c->source()->point()), b = to_vec(c->target()->point());
      area2 += cross(a, b);
      ++c;
    } while (c != end);
    // A loop may start in the middle of a chain: merge the last use into the first.
    if (uses.size() > 1 && uses.front().chain == uses.back().chain &&
        uses.front().reversed == uses.back().reversed)
      uses.pop_back();
    return uses;
  };
  for (std::size_t i = 0; i < faces.size(); ++i) {
    Arrangement::Face_handle f = faces[i];
    MapFace& mf = snap.faces[i];
    mf.inside_domain = state[i] == 1;
    double a2 = 0;
    mf.outer = loop_of(f->outer_ccb(), a2);
    for (auto h = f->inner_ccbs_begin(); h != f->inner_ccbs_end(); ++h)
      mf.holes.push_back(loop_of(*h, a2));
    mf.area = 0.5 * a2;
  }
  snap.chain_faces.assign(snap.chains.size(), {-1, -1});
  for (auto he = arr.halfedges_begin(); he != arr.halfedges_end(); ++he) {
    const auto [chain, reversed] = he->data();
    snap.chain_faces[chain][reversed ? 1 : 0] = he->face()->data();
  }
}

MapSnapshot PlanarMap::snapshot() {
  MapSnapshot snap;
  impl_->number_chains(snap);
  const std::vector<int> state = impl_->classify_faces();
  impl_->describe_faces(state, snap);
  return snap;
}

std::vector<std::array<Vec2, 2>> PlanarMap::segments() const {
  std::vector<std::array<Vec2, 2>> out;
  out.reserve(impl_->arr.number_of_edges());
  for (auto e = impl_->arr.edges_begin(); e != impl_->arr.edges_end(); ++e)
    out.push_back({to_vec(e->source()->point()), to_vec(e->target()->point())});
  return out;
}

std::vector<int> PlanarMap::locate(const std::vector<Vec2>& points) const {
  std::vector<Point> queries;
  queries.reserve(points.size());
  for (const Vec2& p : points) queries.emplace_back(p.x, p.y);
  using Result = CGAL::Arr_point_location_result<Arrangement>::Type;
  std::vector<std::pair<Point, Result>> results;
  results.reserve(points.size());
  CGAL::locate(impl_->arr, queries.begin(), queries.end(), std::back_inserter(results));
  // The sweep reports in its own order: map back by point.
  std::map<std::pair<double, double>, int> face_of;
  for (const auto& [p, r] : results) {
    int face = -1;
    if (const auto* f = boost::get<Arrangement::Face_const_handle>(&r))
      face = (*f)->is_unbounded() ? -1 : (*f)->data();
    face_of[{CGAL::to_double(p.x()), CGAL::to_double(p.y())}] = face;
  }
  std::vector<int> out(points.size(), -1);
  for (std::size_t i = 0; i < points.size(); ++i) out[i] = face_of[{points[i].x, points[i].y}];
  return out;
}

}  // namespace tl
