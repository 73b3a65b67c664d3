// Mesh validation: each defect gives its error naming the element; safe repairs are made.
#include <gtest/gtest.h>

#include <cmath>

#include "core/error.h"
#include "field/mesh_validation.h"

namespace tl {
namespace {

// Two triangles forming the unit square.
TensorField2 square() {
  TensorField2 f;
  f.mesh.points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  f.mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
  f.tensors.assign(4, SymTensor2{1, 0, 2});
  return f;
}

std::string error_of(TensorField2 f) {
  try {
    validate_and_repair(f, "mesh.vtu");
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "mesh.vtu");
    EXPECT_FALSE(e.fix().empty()) << e.what();
    return e.place() + ": " + e.message();
  }
  return "no error";
}

TEST(MeshValidation, AcceptsAGoodMesh) {
  TensorField2 f = square();
  const ValidationReport r = validate_and_repair(f, "x");
  EXPECT_EQ(r.reoriented_triangles, 0u);
  EXPECT_EQ(r.removed_vertices, 0u);
}

TEST(MeshValidation, ErrorsNameTheElement) {
  struct Case {
    const char* name;
    void (*mutate)(TensorField2&);
    const char* expected;
  };
  const Case cases[] = {
      {"index out of range", [](TensorField2& f) { f.mesh.triangles[1][2] = 9; },
       "triangle 1: vertex index 9 out of range"},
      {"every triangle degenerate",
       [](TensorField2& f) {
         f.mesh.points = {{0, 0}, {1, 0}, {2, 0}, {3, 0}};  // all on one line
       },
       "every triangle of the mesh is degenerate"},
      {"NaN tensor", [](TensorField2& f) { f.tensors[3].xy = NAN; }, "point 3: non-finite tensor"},
      {"infinite point", [](TensorField2& f) { f.mesh.points[1].x = INFINITY; },
       "point 1: non-finite coordinate"},
      {"no triangles", [](TensorField2& f) { f.mesh.triangles.clear(); },
       "the mesh has no triangles"},
      {"tensor count", [](TensorField2& f) { f.tensors.pop_back(); },
       "the field has 3 tensors for 4 points"},
      {"non-manifold edge",
       [](TensorField2& f) {
         f.mesh.points.push_back({0.5, -1});
         f.tensors.push_back({});
         f.mesh.triangles.push_back({0, 4, 2});  // a third triangle on edge (0, 2)
       },
       "non-manifold edge (0, 2)"},
      {"folded triangle",
       [](TensorField2& f) {
         f.mesh.points.push_back({0.9, 0.2});
         f.tensors.push_back({});
         f.mesh.triangles.push_back({0, 1, 4});  // overlaps triangle 0 on the same side of (0, 1)
       },
       "folded (inverted) triangle"},
  };
  for (const Case& c : cases) {
    TensorField2 f = square();
    c.mutate(f);
    EXPECT_NE(error_of(f).find(c.expected), std::string::npos)
        << c.name << " gave: " << error_of(f);
  }
}

// Issue 34: an unused point far away (1e12) once made the bounding box, and so the zero-area
// threshold, so large that triangle 0 was refused as "zero-area".
TEST(MeshValidation, AFarUnusedPointDoesNotMakeTrianglesZeroArea) {
  TensorField2 f = square();
  f.mesh.points.push_back({1e12, 1e12});
  f.tensors.push_back(SymTensor2{1, 0, 2});
  const ValidationReport r = validate_and_repair(f, "x");
  EXPECT_EQ(r.removed_vertices, 1u);
  EXPECT_EQ(f.mesh.triangles.size(), 2u);
}

TEST(MeshValidation, RepairsWindingAndUnusedVertices) {
  TensorField2 f = square();
  f.mesh.triangles[1] = {0, 3, 2};                      // clockwise
  f.mesh.points.insert(f.mesh.points.begin(), {5, 5});  // unused, with a NaN tensor
  f.tensors.insert(f.tensors.begin(), SymTensor2{NAN, 0, 0});
  for (auto& t : f.mesh.triangles)
    for (auto& v : t) ++v;
  const ValidationReport r = validate_and_repair(f, "x");
  EXPECT_EQ(r.reoriented_triangles, 1u);
  EXPECT_EQ(r.removed_vertices, 1u);
  ASSERT_EQ(f.mesh.points.size(), 4u);
  for (const auto& t : f.mesh.triangles) {
    const Vec2 a = f.mesh.points[t[0]], b = f.mesh.points[t[1]], c = f.mesh.points[t[2]];
    EXPECT_GT(cross(b - a, c - a), 0);
  }
  for (const auto& t : f.tensors) EXPECT_TRUE(std::isfinite(t.xx));
}

}  // namespace
}  // namespace tl
