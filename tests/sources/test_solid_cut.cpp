// Plane cuts of solids (solid_cut.h) against geometry and closed forms: the worked
// example, a cube of tetrahedra cut off-grid, through a layer of vertices and obliquely through
// vertices (no slivers, no duplicate points, the exact area), a linear stress exact at every
// cut point, and the errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>

#include "core/error.h"
#include "sources/solid_cut.h"

namespace tl {
namespace {

// A linear stress in world axes (9 values, row-major, symmetric).
std::array<double, 9> linear_stress(Vec3 p) {
  const double xx = 1 + p.x - 2 * p.z, yy = 0.5 * p.y, zz = p.x + p.y, xy = 0.25 + p.z,
               xz = -0.5 * p.y, yz = 0.3;
  return {xx, xy, xz, xy, yy, yz, xz, yz, zz};
}

// The unit cube as n³ small cubes of six tetrahedra each (Freudenthal: the paths from a
// cube's lowest to its highest corner along the axes in every order), conforming across cubes.
VtkDataset cube_of_tetrahedra(int n) {
  VtkDataset ds;
  const auto id = [n](int i, int j, int k) {
    return static_cast<uint32_t>((k * (n + 1) + j) * (n + 1) + i);
  };
  VtkArray stress{"stress", 9, {}};
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        ds.points.push_back({double(i) / n, double(j) / n, double(k) / n});
        const auto s = linear_stress(ds.points.back());
        stress.values.insert(stress.values.end(), s.begin(), s.end());
      }
  const int order[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        for (const auto& o : order) {
          int c[3] = {i, j, k};
          std::array<uint32_t, 4> tet{};
          tet[0] = id(c[0], c[1], c[2]);
          for (int s = 0; s < 3; ++s) {
            ++c[o[s]];
            tet[s + 1] = id(c[0], c[1], c[2]);
          }
          VtkDataset::SolidCell cell;
          std::copy(tet.begin(), tet.end(), cell.v.begin());
          cell.cell = static_cast<uint32_t>(ds.solids.size());
          cell.type = 10;
          ds.solids.push_back(cell);
        }
  ds.cells = ds.solids.size();
  ds.point_arrays.push_back(stress);
  return ds;
}

// The same cube as n³ hexahedra (VTK_HEXAHEDRON: bottom face counter-clockwise, then the top).
VtkDataset cube_of_hexahedra(int n) {
  VtkDataset ds = cube_of_tetrahedra(n);
  ds.solids.clear();
  const auto id = [n](int i, int j, int k) {
    return static_cast<uint32_t>((k * (n + 1) + j) * (n + 1) + i);
  };
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        VtkDataset::SolidCell c;
        c.v = {id(i, j, k),     id(i + 1, j, k),     id(i + 1, j + 1, k),     id(i, j + 1, k),
               id(i, j, k + 1), id(i + 1, j, k + 1), id(i + 1, j + 1, k + 1), id(i, j + 1, k + 1)};
        c.cell = static_cast<uint32_t>(ds.solids.size());
        c.type = 12;
        ds.solids.push_back(c);
      }
  ds.cells = ds.solids.size();
  return ds;
}

double area(const VtkDataset& ds, double* smallest = nullptr) {
  double a = 0, least = 1e300;
  for (const auto& t : ds.triangles) {
    const double at =
        0.5 * length(cross(ds.points[t[1]] - ds.points[t[0]], ds.points[t[2]] - ds.points[t[0]]));
    a += at, least = std::min(least, at);
  }
  if (smallest) *smallest = least;
  return a;
}

std::size_t coincident_pairs(const VtkDataset& ds) {
  std::size_t pairs = 0;
  for (std::size_t a = 0; a < ds.points.size(); ++a)
    for (std::size_t b = a + 1; b < ds.points.size(); ++b)
      pairs += length(ds.points[a] - ds.points[b]) < 1e-9;
  return pairs;
}

TEST(SolidCut, WorkedExample) {
  VtkDataset ds;
  ds.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  ds.solids = {{{0, 1, 2, 3}, 0, 10}};
  ds.cells = 1;
  const VtkDataset cut = cut_solid(ds, {{0, 0, 0.5}, {0, 0, 1}}, "tet.vtu");
  ASSERT_EQ(cut.triangles.size(), 1u);
  EXPECT_DOUBLE_EQ(area(cut), 0.125);
  for (const Vec3& p : cut.points) EXPECT_DOUBLE_EQ(p.z, 0.5);
}

TEST(SolidCut, CubeCutsHaveTheirAreaNoSliversAndExactLinearStress) {
  for (const VtkDataset& cube : {cube_of_tetrahedra(4), cube_of_hexahedra(4)}) {
    SCOPED_TRACE(cube.solids.front().type == 10 ? "tetrahedra" : "hexahedra");
    struct Case {
      const char* name;
      SolidCut cut;
      double area;
    };
    const Case cases[] = {
        {"off the grid, z = 0.37", {{0, 0, 0.37}, {0, 0, 1}}, 1.0},
        {"through a layer of vertices, x = 0.5", {{0.5, 0, 0}, {1, 0, 0}}, 1.0},
        {"along the cube's face z = 0", {{0, 0, 0}, {0, 0, -1}}, 1.0},
        // x + y + z = 1.5 through vertices (i + j + k = 6): a regular hexagon of side √2/2.
        {"oblique through vertices", {{0.5, 0.5, 0.5}, {1, 1, 1}}, 3 * std::sqrt(3.0) / 4},
        // Oblique and off every vertex: x + 2y = 1.3 crosses the cube in a rectangle of height 1
        // and length |(1, 0.15) − (0, 0.65)| = √1.25.
        {"oblique off the vertices", {{1.3, 0, 0}, {1, 2, 0}}, std::sqrt(1.25)},
    };
    for (const Case& c : cases) {
      SCOPED_TRACE(c.name);
      const VtkDataset cut = cut_solid(cube, c.cut, "cube.vtu");
      double smallest = 0;
      EXPECT_NEAR(area(cut, &smallest), c.area, 1e-12);
      EXPECT_GT(smallest, 1e-6);  // no slivers
      EXPECT_EQ(coincident_pairs(cut), 0u);
      const VtkArray& s = cut.point_arrays.front();
      ASSERT_EQ(s.values.size(), 9 * cut.points.size());
      for (std::size_t i = 0; i < cut.points.size(); ++i) {
        const auto exact = linear_stress(cut.points[i]);
        for (int k = 0; k < 9; ++k) EXPECT_NEAR(s.values[9 * i + k], exact[k], 1e-12);
      }
    }
  }
}

TEST(SolidCut, WedgesAndPyramidsByTheirCorners) {
  VtkDataset wedge;
  wedge.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {0, 1, 1}};
  wedge.solids = {{{0, 1, 2, 3, 4, 5}, 0, 13}};
  EXPECT_NEAR(area(cut_solid(wedge, {{0, 0, 0.5}, {0, 0, 1}}, "w.vtu")), 0.5, 1e-12);
  EXPECT_NEAR(area(cut_solid(wedge, {{0.5, 0, 0}, {1, 0, 0}}, "w.vtu")), 0.5, 1e-12);
  VtkDataset pyramid;
  pyramid.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.5, 1}};
  pyramid.solids = {{{0, 1, 2, 3, 4}, 0, 14}};
  EXPECT_NEAR(area(cut_solid(pyramid, {{0, 0, 0.5}, {0, 0, 1}}, "p.vtu")), 0.25, 1e-12);
}

TEST(SolidCut, AFaceInThePlaneComesOnceAndMissesAreErrors) {
  const VtkDataset cube = cube_of_tetrahedra(2);
  // z = 0.5 is a layer of faces: each of the 4 squares' two triangles, once, whichever way the
  // normal points; so is the solid's own face z = 0.
  for (const VtkDataset& solid : {cube, cube_of_hexahedra(2)})
    for (const SolidCut& c : {SolidCut{{0, 0, 0.5}, {0, 0, 1}}, SolidCut{{0, 0, 0.5}, {0, 0, -1}},
                              SolidCut{{0, 0, 0}, {0, 0, 1}}, SolidCut{{0, 0, 0}, {0, 0, -1}}}) {
      const VtkDataset cut = cut_solid(solid, c, "c.vtu");
      EXPECT_EQ(cut.triangles.size(), 8u);
      EXPECT_NEAR(area(cut), 1.0, 1e-12);
    }
  try {
    cut_solid(cube, {{0, 0, 2}, {0, 0, 1}}, "c.vtu");
    ADD_FAILURE() << "a cut that misses the solid was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("the plane misses the solid"), std::string::npos);
  }
  EXPECT_THROW(cut_solid(VtkDataset{}, {{0, 0, 0}, {0, 0, 1}}, "flat.vtu"), InputError);
}

TEST(SolidCut, ParsesOriginAndNormal) {
  const SolidCut c = parse_solid_cut("origin=0,0.5,1,normal=1,-2,3e0", "--cut");
  EXPECT_EQ(c.origin.y, 0.5);
  EXPECT_EQ(c.normal.y, -2);
  EXPECT_EQ(c.normal.z, 3);
  for (const char* bad : {"origin=0,0,0", "normal=0,0,1,origin=0,0,0", "origin=0,0,normal=0,0,1",
                          "origin=0,0,0,normal=0,0,0", "origin=a,0,0,normal=0,0,1"})
    EXPECT_THROW(parse_solid_cut(bad, "--cut"), InputError) << bad;
}

}  // namespace
}  // namespace tl
