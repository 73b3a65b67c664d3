// FEM cell types as linear triangles (vtk_cells.h), each against a split worked by hand, and a
// mixed mesh read end to end with its cell data following the cells.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "core/error.h"
#include "sources/vtk_cells.h"
#include "sources/vtk_dataset.h"
#include "sources/vtu_reader.h"

namespace tl {
namespace {

using Tris = std::vector<std::array<uint32_t, 3>>;

Tris split(int type, std::vector<uint32_t> ids, const std::vector<Vec3>& p) {
  Tris out;
  EXPECT_EQ(split_vtk_cell(type, ids, p, "f", "cell 0", out), CellSplit::kTriangles);
  return out;
}

double area(const Tris& t, const std::vector<Vec3>& p) {
  double a = 0;
  for (const auto& tri : t) a += 0.5 * length(cross(p[tri[1]] - p[tri[0]], p[tri[2]] - p[tri[0]]));
  return a;
}

TEST(VtkCells, QuadsSplitAlongTheShorterDiagonal) {
  // 0 (0,0), 1 (3,0), 2 (3,1), 3 (0.5,1): diagonal 0–2 = √10, 1–3 = √7.25: split along 1–3.
  const std::vector<Vec3> p = {{0, 0, 0}, {3, 0, 0}, {3, 1, 0}, {0.5, 1, 0}};
  EXPECT_EQ(split(9, {0, 1, 2, 3}, p), (Tris{{0, 1, 3}, {1, 2, 3}}));
  const std::vector<Vec3> sq = {{0, 0, 0}, {2, 0, 0}, {2, 1, 0}, {0, 1, 0}};
  EXPECT_EQ(split(9, {0, 1, 2, 3}, sq), (Tris{{0, 1, 2}, {0, 2, 3}}));  // a tie: 0–2
  // A pixel's nodes run x then y: (0, 1, 3, 2) is its quad.
  const std::vector<Vec3> px = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  EXPECT_EQ(split(8, {0, 1, 2, 3}, px), (Tris{{0, 1, 3}, {0, 3, 2}}));
}

TEST(VtkCells, QuadraticCellsSplitThroughTheirNodes) {
  // Quadratic triangle: corners 0, 1, 2, midpoints 3 (0–1), 4 (1–2), 5 (2–0).
  const std::vector<Vec3> t6 = {{0, 0, 0}, {2, 0, 0}, {0, 2, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  const Tris a = split(22, {0, 1, 2, 3, 4, 5}, t6);
  EXPECT_EQ(a.size(), 4u);
  EXPECT_NEAR(area(a, t6), 2, 1e-12);
  // Quadratic quad on [0,2]²: four corner triangles and the inner diamond (a tie: 4–6).
  const std::vector<Vec3> q8 = {{0, 0, 0}, {2, 0, 0}, {2, 2, 0}, {0, 2, 0},
                                {1, 0, 0}, {2, 1, 0}, {1, 2, 0}, {0, 1, 0}};
  const Tris b = split(23, {0, 1, 2, 3, 4, 5, 6, 7}, q8);
  EXPECT_EQ(b.size(), 6u);
  EXPECT_NEAR(area(b, q8), 4, 1e-12);
  std::vector<Vec3> q9 = q8;
  q9.push_back({1, 1, 0});
  const Tris c = split(28, {0, 1, 2, 3, 4, 5, 6, 7, 8}, q9);
  EXPECT_EQ(c.size(), 8u);
  EXPECT_NEAR(area(c, q9), 4, 1e-12);
  for (const auto& tri : c) EXPECT_EQ(tri[2], 8u);  // all around the centre node
}

// VTK's Lagrange node order, as VTK 9.1 itself gives it (vtkLagrangeTriangle's parametric
// coordinates and vtkLagrangeQuadrilateral::PointIndexFromIJK, printed by python3-vtk9):
// node k of the cell sits at lattice point (i, j) of an order-n cell.
const std::vector<std::array<int, 2>> kTriangle3 = {{0, 0}, {3, 0}, {0, 3}, {1, 0}, {2, 0},
                                                    {2, 1}, {1, 2}, {0, 2}, {0, 1}, {1, 1}};
const std::vector<std::array<int, 2>> kQuad2 = {{0, 0}, {2, 0}, {2, 2}, {0, 2}, {1, 0},
                                                {2, 1}, {1, 2}, {0, 1}, {1, 1}};
const std::vector<std::array<int, 2>> kQuad3 = {{0, 0}, {3, 0}, {3, 3}, {0, 3}, {1, 0}, {2, 0},
                                                {3, 1}, {3, 2}, {1, 3}, {2, 3}, {0, 1}, {0, 2},
                                                {1, 1}, {2, 1}, {1, 2}, {2, 2}};

// Nodes placed by VTK's order: the split must tile the cell with n² (2n²) triangles of equal
// area, each a lattice cell — any node taken for another overlaps or flips one.
void expect_lattice_split(int type, const std::vector<std::array<int, 2>>& lattice, int n,
                          double cell_area) {
  std::vector<Vec3> p;
  std::vector<uint32_t> ids;
  for (const auto& [i, j] : lattice) {
    ids.push_back(static_cast<uint32_t>(p.size()));
    p.push_back({static_cast<double>(i), static_cast<double>(j), 0});
  }
  const Tris t = split(type, ids, p);
  const std::size_t expected = type == 69 ? static_cast<std::size_t>(n * n) : 2u * n * n;
  ASSERT_EQ(t.size(), expected);
  EXPECT_DOUBLE_EQ(area(t, p), cell_area);
  for (const auto& tri : t) {
    EXPECT_DOUBLE_EQ(area({tri}, p), 0.5);
    for (int k = 0; k < 3; ++k) EXPECT_LE(length(p[tri[k]] - p[tri[(k + 1) % 3]]), 1.5);
  }
}

TEST(VtkCells, LagrangeCellsSplitOnTheirNodeLattice) {
  expect_lattice_split(69, {{0, 0}, {1, 0}, {0, 1}}, 1, 0.5);  // dolfinx's linear triangle
  expect_lattice_split(69, {{0, 0}, {2, 0}, {0, 2}, {1, 0}, {1, 1}, {0, 1}}, 2, 2);
  expect_lattice_split(69, kTriangle3, 3, 4.5);
  expect_lattice_split(70, {{0, 0}, {1, 0}, {1, 1}, {0, 1}}, 1, 1);
  expect_lattice_split(70, kQuad2, 2, 4);
  expect_lattice_split(70, kQuad3, 3, 9);
  const std::vector<Vec3> p(15, Vec3{0, 0, 0});
  Tris out;
  try {
    split_vtk_cell(69, std::vector<uint32_t>(15, 0), p, "f.vtu", "cell 2", out);  // order 4
    ADD_FAILURE() << "an order-4 triangle was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("VTK_LAGRANGE_TRIANGLE (69) with 15 nodes"),
              std::string::npos)
        << e.what();
  }
}

TEST(VtkCells, TriangleStripsGiveEachThreeConsecutivePoints) {
  const std::vector<Vec3> p = {{0, 0, 0}, {0, 1, 0}, {1, 0, 0}, {1, 1, 0}, {2, 0, 0}};
  const Tris t = split(6, {0, 1, 2, 3, 4}, p);
  ASSERT_EQ(t.size(), 3u);
  EXPECT_EQ(t[1], (std::array<uint32_t, 3>{1, 2, 3}));
  EXPECT_DOUBLE_EQ(area(t, p), 1.5);
}

TEST(VtkCells, LinesAreSkippedAndOtherTypesNamed) {
  const std::vector<Vec3> p = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  Tris out;
  EXPECT_EQ(split_vtk_cell(3, {0, 1}, p, "f", "cell 3", out), CellSplit::kSkipped);
  EXPECT_EQ(split_vtk_cell(1, {0}, p, "f", "cell 4", out), CellSplit::kSkipped);
  EXPECT_TRUE(out.empty());
  try {
    split_vtk_cell(78, {0, 1, 2, 3}, p, "f.vtu", "cell 7", out);
    ADD_FAILURE() << "a Bezier tetrahedron was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("cell 7: unsupported cell VTK_BEZIER_TETRAHEDRON (78)"),
              std::string::npos)
        << e.what();
    EXPECT_NE(e.fix().find("cut it with a plane"), std::string::npos) << e.fix();
  }
  EXPECT_THROW(split_vtk_cell(22, {0, 1, 2}, p, "f", "c", out), InputError);  // 3 of 6 nodes
  // A tetrahedron is kept whole (by its corners), for a cut (solid_cut.h).
  EXPECT_EQ(split_vtk_cell(10, {0, 1, 2, 3}, p, "f", "c", out), CellSplit::kSolid);
  EXPECT_TRUE(out.empty());
}

// A mixed mesh: a quad [0,2]×[0,1] (cell 0), a line on its bottom edge (cell 1, skipped) and a
// triangle (2,0) (3,0) (2,1) (cell 2), with a 3-component cell array. The quad's two triangles
// carry its tensor, the line's tuple is unused.
TEST(VtkCells, MixedMeshWithCellDataReadsEndToEnd) {
  const std::string vtu = R"(<?xml version="1.0"?>
<VTKFile type="UnstructuredGrid" version="1.0" byte_order="LittleEndian">
  <UnstructuredGrid>
    <Piece NumberOfPoints="5" NumberOfCells="3">
      <Points><DataArray type="Float64" NumberOfComponents="3" format="ascii">
        0 0 0  2 0 0  2 1 0  0 1 0  3 0 0</DataArray></Points>
      <Cells>
        <DataArray type="Int64" Name="connectivity" format="ascii">0 1 2 3  0 1  1 4 2</DataArray>
        <DataArray type="Int64" Name="offsets" format="ascii">4 6 9</DataArray>
        <DataArray type="UInt8" Name="types" format="ascii">9 3 5</DataArray>
      </Cells>
      <CellData>
        <DataArray type="Float64" Name="stress" NumberOfComponents="3" format="ascii">
          1 2 0.5  99 99 99  4 5 -1</DataArray>
      </CellData>
    </Piece>
    <FieldData>
      <DataArray type="String" Name="unit" NumberOfTuples="1" format="ascii">77 80 97 0</DataArray>
    </FieldData>
  </UnstructuredGrid>
</VTKFile>
)";
  const std::vector<char> bytes(vtu.begin(), vtu.end());
  const VtkDataset ds = read_vtu(bytes, "mixed.vtu");
  EXPECT_EQ(ds.triangles.size(), 3u);
  EXPECT_EQ(ds.cells, 3u);
  EXPECT_EQ(ds.skipped_cells, 1u);
  EXPECT_EQ(ds.triangle_cell, (std::vector<uint32_t>{0, 0, 2}));
  const TensorField2 f = to_tensor_field(ds, "mixed.vtu");  // "stress" found by its name
  EXPECT_EQ(f.unit, "MPa");  // VTK's string field data: ASCII codes ending in 0
  // Point 0 and 3 touch only the quad: its tensor exactly.
  EXPECT_DOUBLE_EQ(f.tensors[0].xx, 1);
  EXPECT_DOUBLE_EQ(f.tensors[3].yy, 2);
  // Point 4 touches only the triangle.
  EXPECT_DOUBLE_EQ(f.tensors[4].xy, -1);
  // Point 1 (2,0): of the quad's triangles (split along 0–2, a tie) only (0, 1, 2), area 1,
  // holds it, and the triangle, area 0.5: (1·1 + 4·0.5)/1.5 = 2 in xx; point 2 (2,1) has
  // both quad triangles (areas 1, 1) and the triangle: (1·2 + 4·0.5)/2.5 = 1.6.
  EXPECT_NEAR(f.tensors[1].xx, (1 * 1 + 4 * 0.5) / 1.5, 1e-12);
  EXPECT_NEAR(f.tensors[2].xx, (1 * 2 + 4 * 0.5) / 2.5, 1e-12);
  bool said = false;
  for (const std::string& n : f.notes) said |= n.find("1 vertex and line cells skipped") == 0;
  EXPECT_TRUE(said) << (f.notes.empty() ? std::string("no notes") : f.notes[0]);
}

}  // namespace
}  // namespace tl
