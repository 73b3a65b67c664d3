// Mesh repairs (mesh_repair.h): welding, degenerate and sliver triangles, each on a mesh worked
// by hand; the mesh that comes out conforms (every inner side shared by two triangles) and keeps
// its area.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "field/mesh_repair.h"
#include "field/mesh_validation.h"

namespace tl {
namespace {

double area(const TensorField2& f) {
  double a = 0;
  for (const auto& t : f.mesh.triangles)
    a += 0.5 * cross(f.mesh.points[t[1]] - f.mesh.points[t[0]],
                     f.mesh.points[t[2]] - f.mesh.points[t[0]]);
  return a;
}

// Sides used once (the boundary) and more than twice (never allowed).
std::pair<int, int> side_uses(const TensorField2& f) {
  std::map<std::pair<uint32_t, uint32_t>, int> uses;
  for (const auto& t : f.mesh.triangles)
    for (int k = 0; k < 3; ++k)
      ++uses[{std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3])}];
  int once = 0, more = 0;
  for (const auto& [side, n] : uses) once += n == 1, more += n > 2;
  return {once, more};
}

TEST(MeshRepair, SliverGoesAndTheNeighbourAcrossItsLongSideIsSplit) {
  // The header's worked example: the unit square, m = 4 on its diagonal, sliver (0, 4, 2).
  TensorField2 f;
  f.mesh.points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5, 0.5}};
  f.mesh.triangles = {{0, 1, 4}, {1, 2, 4}, {0, 4, 2}, {0, 2, 3}};
  f.tensors.assign(5, SymTensor2{1, 0, 2});
  const MeshRepairs r = repair_mesh(f);
  EXPECT_EQ(r.removed_slivers, 1u);
  EXPECT_EQ(r.split_triangles, 1u);
  ASSERT_EQ(f.mesh.triangles.size(), 4u);
  EXPECT_DOUBLE_EQ(area(f), 1.0);
  EXPECT_EQ(side_uses(f), std::make_pair(4, 0));  // only the square's four sides are single
}

TEST(MeshRepair, SliverOnTheBoundaryIsDropped) {
  TensorField2 f;
  f.mesh.points = {{0, 0}, {2, 0}, {1, 1}, {1, 0}};
  f.mesh.triangles = {{0, 3, 2}, {3, 1, 2}, {0, 1, 3}};  // (0, 1, 3): flat along the bottom
  f.tensors.assign(4, SymTensor2{});
  const MeshRepairs r = repair_mesh(f);
  EXPECT_EQ(r.removed_slivers, 1u);
  EXPECT_EQ(r.split_triangles, 0u);
  EXPECT_EQ(f.mesh.triangles.size(), 2u);
  EXPECT_DOUBLE_EQ(area(f), 1.0);
}

TEST(MeshRepair, CoincidentPointsAreWeldedAndTheirDifferenceReported) {
  // Two triangles of the unit square, each with its own points (as a cutter writes them); the
  // shared diagonal's points carry different tensors on the two sides.
  TensorField2 f;
  f.mesh.points = {{0, 0}, {1, 0}, {1, 1}, {0, 0}, {1, 1}, {0, 1}};
  f.mesh.triangles = {{0, 1, 2}, {3, 4, 5}};
  f.tensors = {{1, 0, 0}, {1, 0, 0}, {1, 0, 0}, {1, 0, 0}, {1.5, 0, 0}, {1, 0, 0}};
  const MeshRepairs r = repair_mesh(f);
  EXPECT_EQ(r.welded_points, 2u);
  EXPECT_NEAR(r.welded_tensor_difference, 0.5 / 1.5, 1e-12);
  EXPECT_EQ(side_uses(f), std::make_pair(4, 0));
  // Points a hair apart (1e-9 of the mesh size) are one; points 1e-3 apart are not.
  f.mesh.points[3] = {1e-9, 0};
  f.mesh.triangles = {{0, 1, 2}, {3, 4, 5}};
  EXPECT_EQ(repair_mesh(f).welded_points, 2u);
  f.mesh.points[3] = {1e-3, 0};
  f.mesh.triangles = {{0, 1, 2}, {3, 4, 5}};
  EXPECT_EQ(repair_mesh(f).welded_points, 1u);
}

TEST(MeshRepair, DegenerateTrianglesAfterWeldingAreDroppedAndValidationReportsAll) {
  // A cutter through a mesh vertex: (0, 3, 4) has points 3 and 0 at the same place.
  TensorField2 f;
  f.mesh.points = {{0, 0}, {1, 0}, {0, 1}, {0, 0}, {0.5, 0.5}};
  f.mesh.triangles = {{0, 1, 2}, {3, 0, 4}};
  f.tensors.assign(5, SymTensor2{1, 0, 0});
  const ValidationReport v = validate_and_repair(f, "cut.vtp");
  EXPECT_EQ(v.repairs.welded_points, 1u);
  EXPECT_EQ(v.repairs.dropped_degenerate, 1u);
  EXPECT_EQ(v.removed_vertices, 2u);  // point 3 (welded) and 4 (only in the degenerate one)
  EXPECT_EQ(f.mesh.triangles.size(), 1u);
  EXPECT_DOUBLE_EQ(area(f), 0.5);
}

}  // namespace
}  // namespace tl
