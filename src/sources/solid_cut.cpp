#include "sources/solid_cut.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <map>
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

  void triangle(uint32_t a, uint32_t b, uint32_t c, uint32_t cell) {
    if (a == b || b == c || a == c) return;
    out_.triangles.push_back({a, b, c});
    out_.triangle_cell.push_back(cell);
  }

  // A face lying in the plane, offered by a tetrahedron above or below it: the one above gives
  // it (the one below only where none is above: the solid's own boundary face).
  void face(std::array<uint32_t, 3> v, bool from_above, uint32_t cell) {
    std::array<uint32_t, 3> key = v;
    std::sort(key.begin(), key.end());
    const auto [it, fresh] = face_index_.emplace(key, faces_.size());
    if (fresh)
      faces_.push_back({v, cell, from_above});
    else if (from_above && !faces_[it->second].from_above)
      faces_[it->second] = {v, cell, true};
  }

  VtkDataset& result() {
    for (const PlaneFace& f : faces_)
      triangle(point_on(f.v[0], f.v[0]), point_on(f.v[1], f.v[1]), point_on(f.v[2], f.v[2]),
               f.cell);
    faces_.clear();
    return out_;
  }
  const Vec3& point(uint32_t id) const { return out_.points[id]; }

 private:
  const VtkDataset& solid_;
  const std::vector<double>& d_;
  VtkDataset out_;
  std::unordered_map<uint64_t, uint32_t> edges_;
  std::unordered_map<uint32_t, uint32_t> vertices_;
  struct PlaneFace {
    std::array<uint32_t, 3> v;
    uint32_t cell;
    bool from_above;
  };
  std::vector<PlaneFace> faces_;
  std::map<std::array<uint32_t, 3>, std::size_t> face_index_;  // few: the faces in the plane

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

// One tetrahedron's section, into `b`.
void cut_tetrahedron(const std::array<uint32_t, 4>& t, uint32_t cell, const std::vector<double>& d,
                     SectionBuilder& b) {
  std::vector<uint32_t> above, below, on;
  for (uint32_t v : t) (d[v] > 0 ? above : d[v] < 0 ? below : on).push_back(v);
  if (on.size() == 3) {  // a face in the plane: one of its two tetrahedra gives it
    b.face({on[0], on[1], on[2]}, !above.empty(), cell);
    return;
  }
  if (above.empty() || below.empty()) return;  // touches at a vertex or an edge, or misses
  std::vector<uint32_t> corners;
  for (uint32_t v : on) corners.push_back(b.point_on(v, v));
  for (uint32_t a : above)
    for (uint32_t c : below) corners.push_back(b.point_on(a, c));
  if (corners.size() == 3) {
    b.triangle(corners[0], corners[1], corners[2], cell);
    return;
  }
  // Four corners (two above, two below): edges a0c0, a0c1, a1c0, a1c1 make the quad
  // a0c0 → a0c1 → a1c1 → a1c0 in order around it; split along its shorter diagonal.
  const uint32_t q[4] = {corners[0], corners[1], corners[3], corners[2]};
  if (length(b.point(q[0]) - b.point(q[2])) <= length(b.point(q[1]) - b.point(q[3]))) {
    b.triangle(q[0], q[1], q[2], cell), b.triangle(q[0], q[2], q[3], cell);
  } else {
    b.triangle(q[0], q[1], q[3], cell), b.triangle(q[1], q[2], q[3], cell);
  }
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
  const std::size_t o = text.find("origin="), n = text.find(",normal=");
  if (o != 0 || n == std::string::npos)
    throw InputError("", where, "'" + text + "' is not origin=x,y,z,normal=a,b,c",
                     "e.g. --cut origin=0,0,0.5,normal=0,0,1");
  SolidCut cut{parse_triple(text.substr(7, n - 7), where), parse_triple(text.substr(n + 8), where)};
  if (!(length(cut.normal) > 0))
    throw InputError("", where, "the cut's normal is zero", "give a normal of nonzero length");
  return cut;
}

VtkDataset cut_solid(const VtkDataset& solid, const SolidCut& cut, const std::string& file) {
  if (solid.tetrahedra.empty())
    throw InputError(file, "cut", "the file has no tetrahedra to cut",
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
  for (std::size_t t = 0; t < solid.tetrahedra.size(); ++t)
    cut_tetrahedron(solid.tetrahedra[t], solid.tetrahedron_cell[t], d, b);
  VtkDataset& out = b.result();
  if (out.triangles.empty())
    throw InputError(file, "cut", "the plane misses the solid (no tetrahedron crosses it)",
                     "move the cut's origin inside the solid");
  out.cells = solid.cells;
  out.cell_arrays = solid.cell_arrays;
  out.field_arrays = solid.field_arrays;
  out.active_tensors = solid.active_tensors;
  out.active_cell_tensors = solid.active_cell_tensors;
  out.unit = solid.unit;
  out.notes = solid.notes;
  out.notes.push_back("cut of " + std::to_string(solid.tetrahedra.size()) +
                      " tetrahedra: " + std::to_string(out.triangles.size()) + " triangles, " +
                      std::to_string(out.points.size()) + " points");
  return out;
}

}  // namespace tl
