#include "sources/solid_cut.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <map>
#include <optional>
#include <unordered_map>

#include "core/error.h"

namespace tl {
namespace {

uint64_t edge_key(uint32_t a, uint32_t b) {
  return (uint64_t{std::min(a, b)} << 32) | std::max(a, b);
}

// The cut mesh being built: its points (one per cut edge or on-plane vertex) and triangles.
class SectionBuilder {
 public:
  SectionBuilder(const VtkDataset& solid, const std::vector<double>& distance)
      : solid_(solid), d_(distance) {
    for (const VtkArray& a : solid.point_arrays)
      out_.point_arrays.push_back({a.name, a.components, {}});
  }

  // The cut point on edge a–b (a vertex itself when it lies on the plane).
  uint32_t point_on(uint32_t a, uint32_t b) {
    if (d_[a] == 0) return vertex(a);
    if (d_[b] == 0) return vertex(b);
    const uint64_t key = edge_key(a, b);
    if (const auto it = edges_.find(key); it != edges_.end()) return it->second;
    const uint32_t lo = std::min(a, b), hi = std::max(a, b);  // the same t from either side
    const double t = d_[lo] / (d_[lo] - d_[hi]);
    const auto id = add([&](const std::vector<double>& v, int k,
                            std::size_t c) { return (1 - t) * v[lo * c + k] + t * v[hi * c + k]; },
                        (1 - t) * solid_.points[lo] + t * solid_.points[hi]);
    edges_.emplace(key, id);
    return id;
  }

  // The cut point already made on a–b (by a tetrahedron whose edge it is), if any.
  std::optional<uint32_t> existing_point_on(uint32_t a, uint32_t b) const {
    const auto it = edges_.find(edge_key(a, b));
    return it == edges_.end() ? std::nullopt : std::optional<uint32_t>(it->second);
  }

  void triangle(uint32_t a, uint32_t b, uint32_t c, uint32_t cell) {
    if (a == b || b == c || a == c) return;
    out_.triangles.push_back({a, b, c});
    out_.triangle_cell.push_back(cell);
  }

  // A face lying in the plane, offered by a cell above or below it: the one above gives it
  // (the one below only where none is above: the solid's own boundary face).
  void face(const std::vector<uint32_t>& v, bool from_above, uint32_t cell) {
    std::array<uint32_t, 4> key{UINT32_MAX, UINT32_MAX, UINT32_MAX, UINT32_MAX};
    std::copy_n(v.begin(), std::min<std::size_t>(v.size(), 4), key.begin());
    std::sort(key.begin(), key.end());
    const auto [it, fresh] = face_index_.emplace(key, faces_.size());
    if (fresh)
      faces_.push_back({v, cell, from_above});
    else if (from_above && !faces_[it->second].from_above)
      faces_[it->second] = {v, cell, true};
  }

  // The faces in the plane, then the mesh.
  VtkDataset& result(Vec3 normal);

  const Vec3& point(uint32_t id) const { return out_.points[id]; }

 private:
  const VtkDataset& solid_;
  const std::vector<double>& d_;
  VtkDataset out_;
  std::unordered_map<uint64_t, uint32_t> edges_;
  std::unordered_map<uint32_t, uint32_t> vertices_;
  struct PlaneFace {
    std::vector<uint32_t> v;  // the solid's vertices
    uint32_t cell;
    bool from_above;
  };
  std::vector<PlaneFace> faces_;
  std::map<std::array<uint32_t, 4>, std::size_t> face_index_;  // few: the faces in the plane

  friend std::vector<uint32_t> around(std::vector<uint32_t>, const SectionBuilder&, Vec3);

  uint32_t vertex(uint32_t v) {
    if (const auto it = vertices_.find(v); it != vertices_.end()) return it->second;
    const auto id = add(
        [&](const std::vector<double>& values, int k, std::size_t c) { return values[v * c + k]; },
        solid_.points[v]);
    vertices_.emplace(v, id);
    return id;
  }
  template <class Value>
  uint32_t add(Value value, Vec3 p) {
    const auto id = static_cast<uint32_t>(out_.points.size());
    out_.points.push_back(p);
    for (std::size_t i = 0; i < solid_.point_arrays.size(); ++i) {
      const VtkArray& a = solid_.point_arrays[i];
      const auto c = static_cast<std::size_t>(a.components);
      for (int k = 0; k < a.components; ++k)
        out_.point_arrays[i].values.push_back(value(a.values, k, c));
    }
    return id;
  }
};

// A linear solid type's corners, edges and quadrilateral faces (by corner, VTK's node order;
// a face's corners in order around it: a tetrahedron beside one splits it by a diagonal).
struct SolidShape {
  std::size_t corners;
  std::vector<std::array<int, 2>> edges;
  std::vector<std::array<int, 4>> quad_faces;
};

const SolidShape& solid_shape(int type) {
  static const SolidShape tet{4, {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}}, {}};
  static const SolidShape voxel{
      8,
      {{0, 1},
       {2, 3},
       {4, 5},
       {6, 7},
       {0, 2},
       {1, 3},
       {4, 6},
       {5, 7},
       {0, 4},
       {1, 5},
       {2, 6},
       {3, 7}},
      {{0, 1, 3, 2}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 3, 7, 6}, {0, 2, 6, 4}, {1, 3, 7, 5}}};
  static const SolidShape hexahedron{
      8,
      {{0, 1},
       {1, 2},
       {2, 3},
       {3, 0},
       {4, 5},
       {5, 6},
       {6, 7},
       {7, 4},
       {0, 4},
       {1, 5},
       {2, 6},
       {3, 7}},
      {{0, 1, 2, 3}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}}};
  static const SolidShape wedge{
      6,
      {{0, 1}, {1, 2}, {2, 0}, {3, 4}, {4, 5}, {5, 3}, {0, 3}, {1, 4}, {2, 5}},
      {{0, 1, 4, 3}, {1, 2, 5, 4}, {2, 0, 3, 5}}};
  static const SolidShape pyramid{
      5, {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {0, 4}, {1, 4}, {2, 4}, {3, 4}}, {{0, 1, 2, 3}}};
  switch (type) {
    case 10:
      return tet;
    case 11:
      return voxel;
    case 12:
      return hexahedron;
    case 13:
      return wedge;
    default:
      return pyramid;
  }
}

// The cut points ordered around their centroid in the plane (a convex cell's section is
// convex, so consecutive points lie on one face of the cell).
std::vector<uint32_t> around(std::vector<uint32_t> ids, const SectionBuilder& b, Vec3 normal) {
  Vec3 c{0, 0, 0};
  for (uint32_t id : ids) c = c + b.point(id);
  c = (1.0 / static_cast<double>(ids.size())) * c;
  const Vec3 helper = std::abs(normal.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
  const Vec3 u = normalized(cross(normal, helper)), w = cross(normal, u);
  std::vector<std::pair<double, uint32_t>> by_angle;
  for (uint32_t id : ids) {
    const Vec3 d = b.point(id) - c;
    by_angle.emplace_back(std::atan2(dot(d, w), dot(d, u)), id);
  }
  std::sort(by_angle.begin(), by_angle.end());
  for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = by_angle[i].second;
  return ids;
}

VtkDataset& SectionBuilder::result(Vec3 normal) {
  for (const PlaneFace& f : faces_) {
    std::vector<uint32_t> ids;
    for (uint32_t v : f.v) ids.push_back(point_on(v, v));
    const std::vector<uint32_t> ring = around(ids, *this, normal);
    for (std::size_t k = 1; k + 1 < ring.size(); ++k)
      triangle(ring[0], ring[k], ring[k + 1], f.cell);
  }
  faces_.clear();
  return out_;
}

// One cell's section, into `b`.
void cut_cell(const VtkDataset::SolidCell& cell, const std::vector<double>& d, Vec3 normal,
              SectionBuilder& b) {
  const SolidShape& shape = solid_shape(cell.type);
  const std::size_t n = shape.corners;
  bool above = false, below = false;
  std::vector<uint32_t> on;
  for (std::size_t k = 0; k < n; ++k) {
    const uint32_t v = cell.v[k];
    above |= d[v] > 0, below |= d[v] < 0;
    if (d[v] == 0) on.push_back(v);
  }
  if (!(above && below)) {  // touches the plane, or misses it
    if (on.size() >= 3) b.face(on, above, cell.cell);
    return;
  }
  std::vector<uint32_t> points;
  for (uint32_t v : on) points.push_back(b.point_on(v, v));
  for (const auto& [i, j] : shape.edges) {
    const uint32_t p = cell.v[static_cast<std::size_t>(i)], q = cell.v[static_cast<std::size_t>(j)];
    if ((d[p] > 0 && d[q] < 0) || (d[p] < 0 && d[q] > 0)) points.push_back(b.point_on(p, q));
  }
  // A face's diagonal that a neighbouring tetrahedron cut: its point lies on this section's
  // side, between two of its corners; it joins the ring so that no point hangs there.
  std::vector<uint32_t> on_diagonals;
  for (const auto& f : shape.quad_faces)
    for (int k = 0; k < 2; ++k) {
      const uint32_t p = cell.v[static_cast<std::size_t>(f[static_cast<std::size_t>(k)])];
      const uint32_t q = cell.v[static_cast<std::size_t>(f[static_cast<std::size_t>(k) + 2])];
      if (!((d[p] > 0 && d[q] < 0) || (d[p] < 0 && d[q] > 0))) continue;
      if (const auto id = b.existing_point_on(p, q)) on_diagonals.push_back(*id);
    }
  points.insert(points.end(), on_diagonals.begin(), on_diagonals.end());
  std::sort(points.begin(), points.end());
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() < 3) return;
  std::vector<uint32_t> ring = around(points, b, normal);
  // Fanned from a point on a side when there is one (at most one per side: a face has one
  // section segment), so that no triangle has three points on one side.
  if (!on_diagonals.empty())
    std::rotate(ring.begin(), std::find(ring.begin(), ring.end(), on_diagonals.front()),
                ring.end());
  for (std::size_t k = 1; k + 1 < ring.size(); ++k)
    b.triangle(ring[0], ring[k], ring[k + 1], cell.cell);
}

Vec3 parse_triple(const std::string& text, const std::string& where) {
  double v[3];
  const char* p = text.data();
  const char* end = p + text.size();
  for (int k = 0; k < 3; ++k) {
    const auto [q, ec] = std::from_chars(p, end, v[k]);
    if (ec != std::errc() || !std::isfinite(v[k]) || (k < 2 && (q == end || *q != ',')) ||
        (k == 2 && q != end))
      throw InputError("", where, "'" + text + "' is not three numbers x,y,z",
                       "write the cut as origin=x,y,z,normal=a,b,c");
    p = q + 1;
  }
  return {v[0], v[1], v[2]};
}

}  // namespace

SolidCut parse_solid_cut(const std::string& text, const std::string& where) {
  const std::size_t o = text.find("origin="), n = text.find(",normal="), u = text.find(",up=");
  if (o != 0 || n == std::string::npos || (u != std::string::npos && u < n))
    throw InputError("", where, "'" + text + "' is not origin=x,y,z,normal=a,b,c[,up=u,v,w]",
                     "e.g. --cut origin=0,0,0.5,normal=0,0,1");
  const std::size_t normal_end = u == std::string::npos ? text.size() : u;
  SolidCut cut{parse_triple(text.substr(7, n - 7), where),
               parse_triple(text.substr(n + 8, normal_end - n - 8), where)};
  if (u != std::string::npos) cut.up = parse_triple(text.substr(u + 4), where);
  if (!(length(cut.normal) > 0))
    throw InputError("", where, "the cut's normal is zero", "give a normal of nonzero length");
  cut_frame(cut, where);  // checks `up`
  return cut;
}

PlaneFrame cut_frame(const SolidCut& cut, const std::string& where) {
  const Vec3 n = normalized(cut.normal);
  const Vec3 origin = dot(cut.origin, n) * n;
  const Vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  if (length(cut.up) > 0) {
    const Vec3 up = cut.up - dot(cut.up, n) * n;
    if (!(length(up) > 1e-9 * length(cut.up)))
      throw InputError("", where, "the cut's up direction is along its normal",
                       "give an up direction that lies in the plane (e.g. up=0,1,0)");
    const Vec3 e2 = normalized(up);
    return {origin, cross(e2, n), e2};
  }
  // The built-in cuts' axes for a plane normal to an axis (plane_cut.h).
  if (std::abs(n.z) == 1) return {origin, axes[0], axes[1]};
  if (std::abs(n.y) == 1) return {origin, axes[0], axes[2]};
  if (std::abs(n.x) == 1) return {origin, axes[1], axes[2]};
  int best = 0;
  for (int k = 1; k < 3; ++k)
    if (std::abs(dot(axes[k], n)) < std::abs(dot(axes[best], n))) best = k;
  const Vec3 e1 = normalized(axes[best] - dot(axes[best], n) * n);
  return {origin, e1, cross(n, e1)};
}

VtkDataset cut_solid(const VtkDataset& solid, const SolidCut& cut, const std::string& file) {
  if (solid.solids.empty())
    throw InputError(file, "cut", "the file has no volume cells to cut",
                     "a planar field is read as it is: drop the cut");
  const Vec3 n = normalized(cut.normal);
  double extent = 0;
  for (const Vec3& p : solid.points)
    extent = std::max({extent, std::abs(p.x), std::abs(p.y), std::abs(p.z)});
  std::vector<double> d(solid.points.size());
  for (std::size_t i = 0; i < d.size(); ++i) {
    d[i] = dot(solid.points[i] - cut.origin, n);
    if (std::abs(d[i]) <= 1e-9 * extent) d[i] = 0;  // on the plane, up to rounding
  }
  SectionBuilder b(solid, d);
  // Tetrahedra first: their cut points on the diagonals of neighbouring cells' quadrilateral
  // faces must exist when those cells are cut (a mixed mesh then conforms).
  for (const VtkDataset::SolidCell& cell : solid.solids)
    if (cell.type == 10) cut_cell(cell, d, n, b);
  for (const VtkDataset::SolidCell& cell : solid.solids)
    if (cell.type != 10) cut_cell(cell, d, n, b);
  VtkDataset& out = b.result(n);
  if (out.triangles.empty())
    throw InputError(file, "cut", "the plane misses the solid (no cell crosses it)",
                     "move the cut's origin inside the solid");
  out.cells = solid.cells;
  out.cell_arrays = solid.cell_arrays;
  out.field_arrays = solid.field_arrays;
  out.active_tensors = solid.active_tensors;
  out.active_cell_tensors = solid.active_cell_tensors;
  out.unit = solid.unit;
  out.notes = solid.notes;
  out.plane = cut_frame(cut, "cut");
  out.notes.push_back("cut of " + std::to_string(solid.solids.size()) +
                      " volume cells: " + std::to_string(out.triangles.size()) + " triangles, " +
                      std::to_string(out.points.size()) + " points");
  return out;
}

}  // namespace tl
