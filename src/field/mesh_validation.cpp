#include "field/mesh_validation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <unordered_map>

#include "core/error.h"
#include "field/mesh_repair.h"

namespace tl {
namespace {

std::string triangle_place(std::size_t t) {
  return "triangle " + std::to_string(t);
}

// Only points that a triangle uses are checked: unused ones are removed anyway.
void check_finite(const TensorField2& field, const std::string& file) {
  std::vector<bool> used(field.mesh.points.size(), false);
  for (const auto& tri : field.mesh.triangles)
    for (uint32_t v : tri) used[v] = true;
  for (std::size_t i = 0; i < field.mesh.points.size(); ++i) {
    if (!used[i]) continue;
    const Vec2 p = field.mesh.points[i];
    if (!std::isfinite(p.x) || !std::isfinite(p.y)) {
      throw InputError(file, "point " + std::to_string(i), "non-finite coordinate",
                       "remove or repair the point in the source data");
    }
  }
  for (std::size_t i = 0; i < field.tensors.size(); ++i) {
    if (!used[i]) continue;
    const SymTensor2& t = field.tensors[i];
    if (!std::isfinite(t.xx) || !std::isfinite(t.xy) || !std::isfinite(t.yy)) {
      throw InputError(file, "point " + std::to_string(i),
                       "non-finite tensor component (NaN or infinity)",
                       "repair the simulation output, or cut the domain to exclude singular "
                       "points");
    }
  }
}

void check_indices(const TriMesh2& mesh, const std::string& file) {
  if (mesh.triangles.empty()) {
    throw InputError(file, "", "the mesh has no triangles",
                     "provide a surface mesh (triangle cells or polygons)");
  }
  const std::size_t n = mesh.points.size();
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    for (uint32_t v : tri) {
      if (v >= n) {
        throw InputError(file, triangle_place(t),
                         "vertex index " + std::to_string(v) + " out of range (the mesh has " +
                             std::to_string(n) + " points)",
                         "check the cell connectivity");
      }
    }
  }
}

// Rejects zero-area triangles and turns clockwise ones counter-clockwise.
std::size_t check_areas_and_orient(TriMesh2& mesh, const std::string& file) {
  // The box of the points the triangles use: a far point no triangle uses (removed below)
  // must not make every triangle look like zero area.
  double xmin = std::numeric_limits<double>::infinity(), xmax = -xmin, ymin = xmin, ymax = -xmin;
  for (const auto& tri : mesh.triangles)
    for (const uint32_t v : tri) {
      const Vec2 p = mesh.points[v];
      xmin = std::min(xmin, p.x), xmax = std::max(xmax, p.x);
      ymin = std::min(ymin, p.y), ymax = std::max(ymax, p.y);
    }
  const double min_area = 1e-14 * (xmax - xmin) * (ymax - ymin);

  std::size_t reoriented = 0;
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    auto& tri = mesh.triangles[t];
    const Vec2 a = mesh.points[tri[0]], b = mesh.points[tri[1]], c = mesh.points[tri[2]];
    const double twice_area = cross(b - a, c - a);
    if (!(std::abs(twice_area) * 0.5 > min_area)) {
      throw InputError(file, triangle_place(t), "zero-area triangle",
                       "remove degenerate cells or merge duplicate points");
    }
    if (twice_area < 0) {
      std::swap(tri[1], tri[2]);
      ++reoriented;
    }
  }
  return reoriented;
}

// After all triangles are counter-clockwise, an edge (a → b) appears at most once in each
// direction: twice in the same direction means two triangles overlap on the same side of it.
void check_edges(const TriMesh2& mesh, const std::string& file) {
  struct EdgeUse {
    uint32_t forward = 0, backward = 0;
    std::size_t first_triangle = 0;
  };
  std::unordered_map<uint64_t, EdgeUse> edges;
  edges.reserve(mesh.triangles.size() * 2);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    for (int k = 0; k < 3; ++k) {
      const uint32_t a = tri[k], b = tri[(k + 1) % 3];
      const uint64_t key = (uint64_t{std::min(a, b)} << 32) | std::max(a, b);
      EdgeUse& use = edges[key];
      if (use.forward + use.backward == 0) use.first_triangle = t;
      (a < b ? use.forward : use.backward) += 1;
      // Named only for an error (built for every edge, the name was most of this check's time).
      const auto edge = [&] {
        return "edge (" + std::to_string(std::min(a, b)) + ", " + std::to_string(std::max(a, b)) +
               ")";
      };
      if (use.forward + use.backward > 2) {
        throw InputError(file, triangle_place(t),
                         "non-manifold " + edge() + ": shared by more than two triangles",
                         "the domain must be a planar surface mesh; remove duplicate or "
                         "overlapping cells");
      }
      if (use.forward > 1 || use.backward > 1) {
        throw InputError(file, triangle_place(t),
                         "folded (inverted) triangle: it overlaps " +
                             triangle_place(use.first_triangle) + " across " + edge(),
                         "the mesh must not fold over itself; repair the cells");
      }
    }
  }
}

std::size_t remove_unreferenced(TensorField2& field) {
  const std::size_t n = field.mesh.points.size();
  std::vector<uint32_t> new_index(n, UINT32_MAX);
  for (const auto& tri : field.mesh.triangles)
    for (uint32_t v : tri) new_index[v] = 0;
  uint32_t next = 0;
  for (std::size_t i = 0; i < n; ++i)
    if (new_index[i] == 0) new_index[i] = next++;
  if (next == n) return 0;
  std::vector<Vec2> points(next);
  std::vector<SymTensor2> tensors(next);
  for (std::size_t i = 0; i < n; ++i) {
    if (new_index[i] == UINT32_MAX) continue;
    points[new_index[i]] = field.mesh.points[i];
    tensors[new_index[i]] = field.tensors[i];
  }
  for (auto& tri : field.mesh.triangles)
    for (uint32_t& v : tri) v = new_index[v];
  field.mesh.points = std::move(points);
  field.tensors = std::move(tensors);
  return n - next;
}

}  // namespace

ValidationReport validate_and_repair(TensorField2& field, const std::string& file) {
  if (field.tensors.size() != field.mesh.points.size()) {
    throw InputError(file, "",
                     "the field has " + std::to_string(field.tensors.size()) + " tensors for " +
                         std::to_string(field.mesh.points.size()) + " points",
                     "give one tensor per point");
  }
  ValidationReport report;
  check_indices(field.mesh, file);
  check_finite(field, file);
  report.repairs = repair_mesh(field);
  if (field.mesh.triangles.empty())
    throw InputError(file, "", "every triangle of the mesh is degenerate (zero area)",
                     "give a mesh with triangles of positive area");
  report.reoriented_triangles = check_areas_and_orient(field.mesh, file);
  check_edges(field.mesh, file);
  // Last, so that every index in an error message above is the file's own.
  report.removed_vertices = remove_unreferenced(field);
  return report;
}

}  // namespace tl
