// Plane cuts of solids (solid_cut.h) against geometry and closed forms: the worked
// example, a cube of tetrahedra cut off-grid, through a layer of vertices and obliquely through
// vertices (no slivers, no duplicate points, the exact area), a linear stress exact at every
// cut point, and the errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

#include "core/error.h"
#include "field/eigen2.h"
#include "sources/cube_load.h"
#include "sources/grid_solid.h"
#include "sources/plane_cut.h"
#include "sources/solid_cut.h"

namespace tl {
namespace {

// A linear stress in world axes (9 values, row-major, symmetric).
std::array<double, 9> linear_stress(Vec3 p) {
  const double xx = 1 + p.x - 2 * p.z, yy = 0.5 * p.y, zz = p.x + p.y, xy = 0.25 + p.z,
               xz = -0.5 * p.y, yz = 0.3;
  return {xx, xy, xz, xy, yy, yz, xz, yz, zz};
}

// The traction on the plane of normal n against the largest norm, for a 9-value tensor.
double traction(const std::array<double, 9>& m, Vec3 n) {
  return length(Vec3{m[0] * n.x + m[1] * n.y + m[2] * n.z, m[3] * n.x + m[4] * n.y + m[5] * n.z,
                     m[6] * n.x + m[7] * n.y + m[8] * n.z});
}
double frobenius(const std::array<double, 9>& m) {
  double s = 0;
  for (double v : m) s += v * v;
  return std::sqrt(s);
}

// The unit cube as n³ small cubes of six tetrahedra each (grid_solid.h), conforming.
VtkDataset cube_of_tetrahedra(int n) {
  VtkDataset ds;
  VtkArray stress{"stress", 9, {}};
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        ds.points.push_back({double(i) / n, double(j) / n, double(k) / n});
        const auto s = linear_stress(ds.points.back());
        stress.values.insert(stress.values.end(), s.begin(), s.end());
      }
  add_grid_tetrahedra(ds, n);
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

// The block [−1, 1]² × [−0.5, 0.5] of the cube (cube_load.h) as n³ cubes of six tetrahedra,
// its nodes holding the two-point load's Boussinesq stress in world axes: a solid sampled from
// the closed form that the built-in cuts sample directly.
VtkDataset boussinesq_block(int n) {
  VtkDataset ds = cube_of_tetrahedra(n);
  const CubeLoadCase loads = two_point_load();
  VtkArray& stress = ds.point_arrays.front();
  stress.values.clear();
  for (Vec3& p : ds.points) {
    p = {2 * p.x - 1, 2 * p.y - 1, p.z - 0.5};
    const Stress3 s = loads.stress_at(p);
    stress.values.insert(stress.values.end(),
                         {s.xx, s.xy, s.xz, s.xy, s.yy, s.yz, s.xz, s.yz, s.zz});
  }
  return ds;
}

// The same cube with hexahedra where x < 0.5 and tetrahedra beyond: a mixed mesh whose
// interface faces are quadrilaterals on one side and pairs of triangles on the other.
VtkDataset mixed_cube(int n) {
  VtkDataset ds = cube_of_tetrahedra(n);
  const VtkDataset hexes = cube_of_hexahedra(n);
  ds.solids.erase(std::remove_if(ds.solids.begin(), ds.solids.end(),
                                 [&](const VtkDataset::SolidCell& c) {
                                   return ds.points[c.v[0]].x < 0.5 - 1e-12;
                                 }),
                  ds.solids.end());
  for (const VtkDataset::SolidCell& c : hexes.solids)
    if (hexes.points[c.v[0]].x < 0.5 - 1e-12) ds.solids.push_back(c);
  for (std::size_t i = 0; i < ds.solids.size(); ++i) ds.solids[i].cell = static_cast<uint32_t>(i);
  ds.cells = ds.solids.size();
  return ds;
}

// The length of the edges only one triangle uses: the section's perimeter when the mesh
// conforms (a point hanging on a side adds the side's parts to it).
double boundary_length(const VtkDataset& ds) {
  std::map<std::pair<uint32_t, uint32_t>, int> uses;
  for (const auto& t : ds.triangles)
    for (int k = 0; k < 3; ++k)
      ++uses[std::minmax(t[static_cast<std::size_t>(k)], t[static_cast<std::size_t>((k + 1) % 3)])];
  double length_once = 0;
  for (const auto& [edge, count] : uses)
    if (count == 1) length_once += length(ds.points[edge.first] - ds.points[edge.second]);
  return length_once;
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

TEST(SolidCut, AMixedMeshOfHexahedraAndTetrahedraConforms) {
  const VtkDataset mixed = mixed_cube(4);
  // x + 2y = 1.3: the rectangle 1 × √1.25 across the interface x = 0.5 (at y = 0.4);
  // x + y + 0.8z = 1.1 and z = 0.37: off every vertex, crossing the interface's diagonals.
  const struct {
    SolidCut cut;
    double area, perimeter;
  } cases[] = {
      {{{1.3, 0, 0}, {1, 2, 0}}, std::sqrt(1.25), 2 + 2 * std::sqrt(1.25)},
      {{{0, 0, 0.37}, {0, 0, 1}}, 1.0, 4.0},
  };
  for (const auto& c : cases) {
    const VtkDataset cut = cut_solid(mixed, c.cut, "mixed.vtu");
    double smallest = 0;
    EXPECT_NEAR(area(cut, &smallest), c.area, 1e-12);
    EXPECT_GT(smallest, 1e-6);
    EXPECT_NEAR(boundary_length(cut), c.perimeter, 1e-12);
    EXPECT_EQ(coincident_pairs(cut), 0u);
  }
  // An oblique plane through the interface: the exact area against a fine tetrahedral cut.
  const SolidCut oblique{{0.5, 0.5, 0.5}, {1, 1, 0.8}};
  const VtkDataset all_tets = cut_solid(cube_of_tetrahedra(4), oblique, "tets.vtu");
  const VtkDataset section = cut_solid(mixed, oblique, "mixed.vtu");
  EXPECT_NEAR(area(section), area(all_tets), 1e-12);
  EXPECT_NEAR(boundary_length(section), boundary_length(all_tets), 1e-12);
}

TEST(SolidCut, FramesKeepTheBuiltInAxesAndFollowUp) {
  // Normal to an axis: the built-in cuts' frames (plane_cut.h), whichever way the normal points.
  for (const char* plane : {"z=0.25", "y=0.25", "x=0.25"})
    for (double sign : {1.0, -1.0}) {
      const PlaneCut builtin = parse_axis_plane(plane, 1.0);
      const Vec3 n = sign * cross(builtin.frame.e1, builtin.frame.e2);
      const PlaneFrame f = cut_frame({{0.25, 0.25, 0.25}, n}, "cut");
      SCOPED_TRACE(plane);
      EXPECT_EQ(length(f.origin - builtin.frame.origin), 0);
      EXPECT_EQ(length(f.e1 - builtin.frame.e1), 0);
      EXPECT_EQ(length(f.e2 - builtin.frame.e2), 0);
    }
  // Oblique: orthonormal, right-handed about the normal, through the plane's point nearest 0.
  const Vec3 n = normalized(Vec3{1, 2, 2});
  const PlaneFrame f = cut_frame({{1, 0, 0}, {1, 2, 2}}, "cut");
  EXPECT_NEAR(length(f.e1), 1, 1e-15);
  EXPECT_NEAR(dot(f.e1, f.e2), 0, 1e-15);
  EXPECT_NEAR(length(cross(f.e1, f.e2) - n), 0, 1e-15);
  EXPECT_NEAR(length(f.origin - (1.0 / 3) * n), 0, 1e-15);
  // `up` is the 2-D y axis, projected into the plane.
  const PlaneFrame u = cut_frame({{0, 0, 0}, {0, 0, 1}, {1, 0, 0.5}}, "cut");
  EXPECT_NEAR(length(u.e2 - Vec3{1, 0, 0}), 0, 1e-15);
  EXPECT_NEAR(length(u.e1 - Vec3{0, -1, 0}), 0, 1e-15);
  EXPECT_THROW(cut_frame({{0, 0, 0}, {0, 0, 1}, {0, 0, 2}}, "cut"), InputError);
}

TEST(SolidCut, TheFieldIsInTheCutsFrameWithItsOutOfPlanePartReported) {
  const VtkDataset cube = cube_of_tetrahedra(4);
  const SolidCut cut{{0.5, 0.5, 0.5}, {1, 1, 1}, {0, 0, 1}};
  const VtkDataset section = cut_solid(cube, cut, "cube.vtu");
  const TensorField2 field = to_tensor_field(section, "cube.vtu");
  const PlaneFrame f = cut_frame(cut, "cut");
  EXPECT_EQ(length(field.frame.e2 - f.e2), 0);
  const Vec3 n = normalized(cut.normal);
  double largest_traction = 0, largest_norm = 0;
  for (std::size_t i = 0; i < section.points.size(); ++i) {
    // The point back in the world, and its tensor: Eᵀ·σ·E of the linear stress there.
    const Vec3 p = field.frame.to_world(field.mesh.points[i]);
    ASSERT_NEAR(length(p - section.points[i]), 0, 1e-12);
    const auto m = linear_stress(p);
    const Stress3 s{m[0], m[4], m[8], m[1], m[2], m[5]};
    const SymTensor2 want = in_plane_part(s, f), got = field.tensors[i];
    EXPECT_NEAR(got.xx, want.xx, 1e-12);
    EXPECT_NEAR(got.xy, want.xy, 1e-12);
    EXPECT_NEAR(got.yy, want.yy, 1e-12);
    largest_traction = std::max(largest_traction, traction(m, n));
    largest_norm = std::max(largest_norm, frobenius(m));
  }
  bool reported = false;
  for (const FieldMetadata& md : field.metadata)
    if (md.name == "tensorloom.cut_out_of_plane") {
      reported = true;
      EXPECT_NEAR(md.values.at(0), largest_traction / largest_norm, 1e-12);
    }
  EXPECT_TRUE(reported);
  bool noted = false;
  for (const std::string& note : field.notes) noted |= note.find("out of the plane") == 0;
  EXPECT_TRUE(noted);
}

// Issue 32's closed form: the Boussinesq block on tetrahedra cut by z = c (through a layer of
// vertices and off it), x = c and an oblique plane is the built-in cut of the same plane — the
// same frame, and its tensors at the cut points to the error of interpolating linearly along
// the cut edges, which is second order: a mesh twice as fine leaves about a quarter of it.
TEST(SolidCut, BoussinesqSolidCutsAreTheBuiltInCutsToInterpolationError) {
  const CubeLoadCase loads = two_point_load();
  const VtkDataset coarse = boussinesq_block(16), fine = boussinesq_block(32);
  const struct {
    const char* name;
    SolidCut cut;
  } cases[] = {{"z = 0, a layer of vertices", {{0, 0, 0}, {0, 0, 1}}},
               {"z = 0.1", {{0, 0, 0.1}, {0, 0, 1}}},
               {"x = 0.3", {{0.3, 0, 0}, {1, 0, 0}}},
               {"oblique", {{0, 0, 0}, {1, 0.5, 2}}}};
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    double error[2] = {0, 0};
    for (int level = 0; level < 2; ++level) {
      const TensorField2 field =
          to_tensor_field(cut_solid(level ? fine : coarse, c.cut, "block.vtu"), "block.vtu");
      double largest = 0;
      for (std::size_t i = 0; i < field.mesh.points.size(); ++i) {
        const SymTensor2 want =
            in_plane_part(loads.stress_at(field.frame.to_world(field.mesh.points[i])), field.frame);
        const SymTensor2 got = field.tensors[i];
        largest = std::max({largest, std::abs(want.xx), std::abs(want.yy), std::abs(want.xy)});
        error[level] = std::max({error[level], std::abs(got.xx - want.xx),
                                 std::abs(got.yy - want.yy), std::abs(got.xy - want.xy)});
      }
      error[level] /= largest;
    }
    if (c.cut.origin.z == 0 && c.cut.normal.z == 1 && c.cut.normal.x == 0) {
      EXPECT_LT(error[1], 1e-12);  // through the nodes: the nodes' own values
      continue;
    }
    // Measured: 1.0 % (z = 0.1), 1.0 % (x = 0.3), 2.0 % (oblique) of the largest component.
    EXPECT_LT(error[1], 0.025);
    EXPECT_LT(error[1], 0.35 * error[0]) << "coarse " << error[0] << ", fine " << error[1];
  }
  const PlaneCut builtin = parse_axis_plane("x=0.3", 1.0);
  const TensorField2 x_cut = to_tensor_field(cut_solid(fine, cases[2].cut, "b.vtu"), "b.vtu");
  EXPECT_EQ(length(x_cut.frame.e1 - builtin.frame.e1) + length(x_cut.frame.e2 - builtin.frame.e2) +
                length(x_cut.frame.origin - builtin.frame.origin),
            0);
}

TEST(SolidCut, ParsesOriginAndNormal) {
  const SolidCut c = parse_solid_cut("origin=0,0.5,1,normal=1,-2,3e0", "--cut");
  EXPECT_EQ(c.origin.y, 0.5);
  EXPECT_EQ(c.normal.y, -2);
  EXPECT_EQ(c.normal.z, 3);
  const SolidCut up = parse_solid_cut("origin=0,0,0,normal=0,0,1,up=1,0,0", "--cut");
  EXPECT_EQ(up.up.x, 1);
  EXPECT_EQ(up.normal.z, 1);
  for (const char* bad : {"origin=0,0,0", "normal=0,0,1,origin=0,0,0", "origin=0,0,normal=0,0,1",
                          "origin=0,0,0,normal=0,0,0", "origin=a,0,0,normal=0,0,1",
                          "origin=0,0,0,normal=0,0,1,up=0,0,1",
                          "origin=0,0,0,up=0,1,0,normal=0,0,1", "origin=0,0,0,normal=0,0,1,up=1,0"})
    EXPECT_THROW(parse_solid_cut(bad, "--cut"), InputError) << bad;
}

}  // namespace
}  // namespace tl
