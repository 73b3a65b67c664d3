#include "sources/vtk_cells.h"

#include "core/error.h"
#include "sources/vtk_dataset.h"

namespace tl {
namespace {

double distance(const std::vector<Vec3>& p, uint32_t a, uint32_t b) {
  return length(p[a] - p[b]);
}

void quad(uint32_t a, uint32_t b, uint32_t c, uint32_t d, const std::vector<Vec3>& p,
          std::vector<std::array<uint32_t, 3>>& out) {
  if (distance(p, a, c) <= distance(p, b, d)) {
    out.push_back({a, b, c}), out.push_back({a, c, d});
  } else {
    out.push_back({a, b, d}), out.push_back({b, c, d});
  }
}

}  // namespace

CellSplit split_vtk_cell(int type, const std::vector<uint32_t>& v, const std::vector<Vec3>& p,
                         const std::string& file, const std::string& where,
                         std::vector<std::array<uint32_t, 3>>& out) {
  const auto need = [&](std::size_t n) {
    if (v.size() != n)
      throw InputError(file, where,
                       vtk_cell_type_name(type) + " with " + std::to_string(v.size()) +
                           " nodes (it has " + std::to_string(n) + ")",
                       "repair the cells");
  };
  for (uint32_t id : v)
    if (id >= p.size())
      throw InputError(file, where, "point id " + std::to_string(id) + " out of range",
                       "the file is corrupt");
  switch (type) {
    case 1:
    case 2:
    case 3:
    case 4:
      return CellSplit::kSkipped;
    case 5:
      need(3);
      out.push_back({v[0], v[1], v[2]});
      return CellSplit::kTriangles;
    case 7: {
      if (v.size() < 3)
        throw InputError(file, where, "polygon with " + std::to_string(v.size()) + " vertices",
                         "repair the cells");
      // Convex: every corner turns the same way about the polygon's (Newell) normal.
      Vec3 normal{0, 0, 0};
      for (std::size_t i = 0; i < v.size(); ++i) {
        const Vec3 a = p[v[i]], b = p[v[(i + 1) % v.size()]];
        normal = normal + Vec3{(a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x),
                               (a.x - b.x) * (a.y + b.y)};
      }
      for (std::size_t i = 0; i < v.size(); ++i) {
        const Vec3 a = p[v[i]], b = p[v[(i + 1) % v.size()]], c = p[v[(i + 2) % v.size()]];
        if (dot(cross(b - a, c - b), normal) < 0)
          throw InputError(file, where,
                           "non-convex polygon (" + std::to_string(v.size()) + " vertices)",
                           "triangulate it first (e.g. vtkTriangleFilter)");
      }
      for (std::size_t i = 1; i + 1 < v.size(); ++i) out.push_back({v[0], v[i], v[i + 1]});
      return CellSplit::kTriangles;
    }
    case 8:
      need(4);
      quad(v[0], v[1], v[3], v[2], p, out);
      return CellSplit::kTriangles;
    case 9:
      need(4);
      quad(v[0], v[1], v[2], v[3], p, out);
      return CellSplit::kTriangles;
    case 22:
      need(6);
      out.push_back({v[0], v[3], v[5]}), out.push_back({v[3], v[1], v[4]});
      out.push_back({v[5], v[4], v[2]}), out.push_back({v[3], v[4], v[5]});
      return CellSplit::kTriangles;
    case 23:
      need(8);
      out.push_back({v[0], v[4], v[7]}), out.push_back({v[1], v[5], v[4]});
      out.push_back({v[2], v[6], v[5]}), out.push_back({v[3], v[7], v[6]});
      quad(v[4], v[5], v[6], v[7], p, out);
      return CellSplit::kTriangles;
    case 28:
      need(9);
      for (int k = 0; k < 4; ++k) {
        out.push_back({v[k], v[4 + k], v[8]});
        out.push_back({v[4 + k], v[(k + 1) % 4], v[8]});
      }
      return CellSplit::kTriangles;
    default:
      throw InputError(file, where,
                       "unsupported cell " + vtk_cell_type_name(type) +
                           "; tensorloom reads triangles, quads, quadratic triangles and quads, "
                           "convex polygons",
                       "triangulate the data first (e.g. vtkDataSetTriangleFilter)");
  }
}

}  // namespace tl
