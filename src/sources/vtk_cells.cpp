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

// Node (i, j) of a Lagrange cell of order n on its lattice, in VTK's ordering: corners, then
// the nodes of each edge in the edge's direction, then the interior (vtkHigherOrderTriangle,
// vtkHigherOrderQuadrilateral). Triangle edges run 0→1, 1→2, 2→0; quadrilateral edges run in
// the direction of growing i or j: 0→1, 1→2, 3→2, 0→3, and the interior goes row by row.
// Orders 1–3, the ones dolfinx writes (an order-4 triangle's interior is itself a triangle
// ordered recursively, not needed here).
std::size_t lagrange_triangle_node(int n, int i, int j) {
  const int k = n - i - j;  // lattice point p0 + i/n (p1 - p0) + j/n (p2 - p0)
  if (i == 0 && j == 0) return 0;
  if (i == n) return 1;
  if (j == n) return 2;
  if (j == 0) return static_cast<std::size_t>(3 + (i - 1));                    // edge 0→1
  if (k == 0) return static_cast<std::size_t>(3 + (n - 1) + (j - 1));          // edge 1→2
  if (i == 0) return static_cast<std::size_t>(3 + 2 * (n - 1) + (n - j - 1));  // edge 2→0
  return static_cast<std::size_t>(3 * n);  // order 3: the one interior node
}

std::size_t lagrange_quad_node(int n, int i, int j) {
  const int m = n - 1;  // nodes inside each edge
  if (j == 0 && (i == 0 || i == n)) return i == 0 ? 0 : 1;
  if (j == n && (i == 0 || i == n)) return i == 0 ? 3 : 2;
  if (j == 0) return static_cast<std::size_t>(4 + (i - 1));
  if (i == n) return static_cast<std::size_t>(4 + m + (j - 1));
  if (j == n) return static_cast<std::size_t>(4 + 2 * m + (i - 1));
  if (i == 0) return static_cast<std::size_t>(4 + 3 * m + (j - 1));
  return static_cast<std::size_t>(4 + 4 * m + (j - 1) * m + (i - 1));
}

// A solid cell's linear type (10 tetrahedron, 11 voxel, 12 hexahedron, 13 wedge, 14 pyramid)
// and its corner count — its first nodes in VTK's order for the quadratic and Lagrange kinds —
// or 0 for a cell that is not a solid the cut reads.
int linear_solid_type(int type) {
  switch (type) {
    case 10:
    case 24:
    case 71:
      return 10;
    case 11:
      return 11;
    case 12:
    case 25:
    case 29:
    case 72:
      return 12;
    case 13:
    case 26:
    case 73:
      return 13;
    case 14:
    case 27:
    case 74:
      return 14;
    default:
      return 0;
  }
}

std::size_t solid_corners(int type) {
  static const std::size_t corners[] = {4, 8, 8, 6, 5};
  const int linear = linear_solid_type(type);
  return linear == 0 ? 0 : corners[linear - 10];
}

// Tetrahedra, voxels, hexahedra, wedges, pyramids and their quadratic, Lagrange and Bézier
// kinds: a solid, which is cut, not triangulated.
bool is_solid_cell(int type) {
  return (type >= 10 && type <= 14) || type == 24 || type == 25 || type == 71 || type == 72 ||
         type == 78 || type == 79;
}

// The order whose node count is `nodes`, or 0.
int lagrange_order(bool triangle, std::size_t nodes) {
  for (int n = 1; n <= 3; ++n)
    if (nodes == static_cast<std::size_t>(triangle ? (n + 1) * (n + 2) / 2 : (n + 1) * (n + 1)))
      return n;
  return 0;
}

// A Lagrange cell as the n² linear triangles (2n² for a quadrilateral) of its node lattice.
void split_lagrange(bool triangle, int n, const std::vector<uint32_t>& v,
                    const std::vector<Vec3>& p, std::vector<std::array<uint32_t, 3>>& out) {
  const auto at = [&](int i, int j) {
    return v[triangle ? lagrange_triangle_node(n, i, j) : lagrange_quad_node(n, i, j)];
  };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      if (!triangle) {
        quad(at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1), p, out);
        continue;
      }
      if (i + j >= n) continue;
      out.push_back({at(i, j), at(i + 1, j), at(i, j + 1)});
      if (i + j < n - 1) out.push_back({at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
    }
}

// A convex polygon as a fan from its first vertex; a non-convex one is refused.
void split_polygon(const std::vector<uint32_t>& v, const std::vector<Vec3>& p,
                   const std::string& file, const std::string& where,
                   std::vector<std::array<uint32_t, 3>>& out) {
  if (v.size() < 3)
    throw InputError(file, where, "polygon with " + std::to_string(v.size()) + " vertices",
                     "repair the cells");
  // Convex: every corner turns the same way about the polygon's (Newell) normal.
  Vec3 normal{0, 0, 0};
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec3 a = p[v[i]], b = p[v[(i + 1) % v.size()]];
    normal = normal +
             Vec3{(a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y)};
  }
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec3 a = p[v[i]], b = p[v[(i + 1) % v.size()]], c = p[v[(i + 2) % v.size()]];
    if (dot(cross(b - a, c - b), normal) < 0)
      throw InputError(file, where,
                       "non-convex polygon (" + std::to_string(v.size()) + " vertices)",
                       "triangulate it first (e.g. vtkTriangleFilter)");
  }
  for (std::size_t i = 1; i + 1 < v.size(); ++i) out.push_back({v[0], v[i], v[i + 1]});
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
  if (solid_corners(type) > 0) {
    if (v.size() < solid_corners(type)) need(solid_corners(type));
    return CellSplit::kSolid;
  }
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
    case 6:  // triangle strip: each three consecutive points (the winding is fixed later)
      if (v.size() < 3)
        throw InputError(file, where, "triangle strip with " + std::to_string(v.size()) + " points",
                         "repair the cells");
      for (std::size_t i = 0; i + 2 < v.size(); ++i) out.push_back({v[i], v[i + 1], v[i + 2]});
      return CellSplit::kTriangles;
    case 7:
      split_polygon(v, p, file, where, out);
      return CellSplit::kTriangles;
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
    case 69:
    case 70: {
      const bool triangle = type == 69;
      const int order = lagrange_order(triangle, v.size());
      if (order == 0)
        throw InputError(file, where,
                         vtk_cell_type_name(type) + " with " + std::to_string(v.size()) +
                             " nodes; tensorloom reads orders 1 to 3 (" +
                             (triangle ? "3, 6 or 10" : "4, 9 or 16") + " nodes)",
                         "write the field at order 3 or lower (dolfinx: interpolate into a "
                         "lower-degree space before writing)");
      split_lagrange(triangle, order, v, p, out);
      return CellSplit::kTriangles;
    }
    default:
      throw InputError(file, where,
                       "unsupported cell " + vtk_cell_type_name(type) +
                           "; tensorloom reads triangles, triangle strips, quads, quadratic and "
                           "Lagrange (orders 1-3) triangles and quads, convex polygons" +
                           (is_solid_cell(type) ? "; this is a 3-D cell" : ""),
                       is_solid_cell(type)
                           ? "cut it with a plane (ParaView's Slice, vtkCutter) and give the slice"
                           : "triangulate the data first (e.g. vtkDataSetTriangleFilter)");
  }
}

void add_vtk_cell(int type, const std::vector<uint32_t>& ids, std::size_t cell,
                  const std::string& file, const std::string& where, VtkDataset& ds) {
  const std::size_t before = ds.triangles.size();
  switch (split_vtk_cell(type, ids, ds.points, file, where, ds.triangles)) {
    case CellSplit::kSkipped:
      ++ds.skipped_cells;
      break;
    case CellSplit::kSolid: {
      VtkDataset::SolidCell c;
      const std::size_t n = solid_corners(type);
      std::copy(ids.begin(), ids.begin() + static_cast<long>(n), c.v.begin());
      c.cell = static_cast<uint32_t>(cell);
      c.type = static_cast<uint8_t>(linear_solid_type(type));
      ds.solids.push_back(c);
      break;
    }
    case CellSplit::kTriangles:
      break;
  }
  for (std::size_t t = before; t < ds.triangles.size(); ++t)
    ds.triangle_cell.push_back(static_cast<uint32_t>(cell));
}

}  // namespace tl
