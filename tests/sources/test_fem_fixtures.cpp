// Fields from a real finite-element code (FreeFEM, tests/data/fem/*.edp) against their closed
// forms, read through the paths FEM output takes: 4-component cell data (the Lamé cylinder,
// plane strain, element averages) and quadratic triangles with a stress-named point array (the
// rotating disk). What each tolerance allows, and why, is said where it is checked.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "sources/read_field.h"
#include "topology/degenerate_points.h"

namespace tl {
namespace {

// Polar stresses to Cartesian, at angle θ.
SymTensor2 cartesian(double srr, double stt, double theta) {
  const double c = std::cos(theta), s = std::sin(theta);
  return {srr * c * c + stt * s * s, (srr - stt) * s * c, srr * s * s + stt * c * c};
}

double max_abs_difference(const SymTensor2& a, const SymTensor2& b) {
  return std::max({std::abs(a.xx - b.xx), std::abs(a.xy - b.xy), std::abs(a.yy - b.yy)});
}

// The longest edge at each vertex: the reach of the triangles averaged into it.
std::vector<double> vertex_reach(const TriMesh2& m) {
  std::vector<double> h(m.points.size(), 0.0);
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) {
      const double e = length(m.points[t[k]] - m.points[t[(k + 1) % 3]]);
      h[t[k]] = std::max(h[t[k]], e), h[t[(k + 1) % 3]] = std::max(h[t[(k + 1) % 3]], e);
    }
  return h;
}

TEST(FemFixtures, LameCylinderCellDataMatchesTheClosedForm) {
  // Found without --array (the one array named like stress), 4 components (zz ignored), cell
  // data fitted at the points.
  const TensorField2 f = read_tensor_field(std::string(TL_TEST_DATA) + "/fem/lame_cylinder.vtk");
  ASSERT_GE(f.notes.size(), 2u);
  const double A = 1.0 / 3, B = 4.0 / 3;
  const std::vector<double> h = vertex_reach(f.mesh);
  double worst = 0, worst_interior = 0;
  for (std::size_t i = 0; i < f.mesh.points.size(); ++i) {
    const Vec2 p = f.mesh.points[i];
    const double r = length(p), theta = std::atan2(p.y, p.x);
    const double err =
        max_abs_difference(f.tensors[i], cartesian(A - B / (r * r), A + B / (r * r), theta));
    // A vertex gets a linear fit of element averages taken up to h away (no worse than their
    // mean, which this bound was made for); the Cartesian components
    // change by at most 4B/r³ per unit length (radially 2B/r³, and the rotation of the frame
    // (σθθ − σrr)/r = 2B/r³), so the error is at most 4B/(r − h)³ · h, plus the FE error
    // (P2 displacements: stresses to O(h²), 0.01 here).
    const double bound = 4 * B / std::pow(r - h[i], 3) * h[i] + 0.01;
    EXPECT_LE(err, bound) << "vertex " << i << " at r = " << r;
    worst = std::max(worst, err);
    if (r > 1.2 && r < 1.8) worst_interior = std::max(worst_interior, err);
  }
  std::printf("Lame: %zu vertices, max error %.4f, away from the walls %.4f\n",
              f.mesh.points.size(), worst, worst_interior);
  EXPECT_GT(worst, 0.0);  // the averaging does change values (the bound above is not vacuous)
}

TEST(FemFixtures, RotatingDiskQuadraticTrianglesMatchTheClosedForm) {
  const TensorField2 f = read_tensor_field(std::string(TL_TEST_DATA) + "/fem/rotating_disk.vtk");
  const double nu = 0.3;
  double worst = 0;
  for (std::size_t i = 0; i < f.mesh.points.size(); ++i) {
    const Vec2 p = f.mesh.points[i];
    const double r2 = dot(p, p);
    const double srr = (3 + nu) / 8 * (1 - r2), stt = (3 + nu) / 8 - (1 + 3 * nu) / 8 * r2;
    worst = std::max(worst,
                     max_abs_difference(f.tensors[i], cartesian(srr, stt, std::atan2(p.y, p.x))));
  }
  std::printf("rotating disk: %zu nodes, max error %.5f (of 0.4125 at the centre)\n",
              f.mesh.points.size(), worst);
  // Stresses interpolated at the P2 nodes from P1-discontinuous derivatives: O(h) at worst,
  // h ≈ 2π/96; the stress gradient is at most (3 + ν)/4 = 0.83 per unit length.
  EXPECT_LT(worst, 0.83 * 2 * std::numbers::pi / 96);
  // Every P2 node is a vertex: 6-node triangles become 4 linear ones.
  EXPECT_GT(f.mesh.triangles.size(), 4 * 1500u);
}

}  // namespace
}  // namespace tl
