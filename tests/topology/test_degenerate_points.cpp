// Degenerate points of linear fields with a known wedge or trisector, rotated and
// translated: location, type, and separatrix angles against the closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "analytic_fields.h"
#include "topology/degenerate_points.h"

namespace tl {
namespace {

using testing::grid_field;
using testing::rotated_linear;

double wrap(double a) {
  a = std::fmod(a, 2 * std::numbers::pi);
  return a < 0 ? a + 2 * std::numbers::pi : a;
}

// Angular distance between two angles.
double angle_gap(double a, double b) {
  const double d = std::abs(wrap(a) - wrap(b));
  return std::min(d, 2 * std::numbers::pi - d);
}

struct Expected {
  double s;  // +1 wedge, −1 trisector
  DegenerateType type;
  std::vector<double> major, minor;  // ray angles before rotation
};

void check(const Expected& e, Vec2 centre, double phi) {
  const TensorField2 f = grid_field(12, -1.03, -0.97, 2.0,
                                    [&](Vec2 q) { return rotated_linear(q, centre, phi, e.s); });
  const DegenerateSearch found = find_degenerate_points(f);
  ASSERT_EQ(found.points.size(), 1u) << "phi " << phi;
  const DegeneratePoint& p = found.points[0];
  EXPECT_NEAR(p.position.x, centre.x, 1e-12);
  EXPECT_NEAR(p.position.y, centre.y, 1e-12);
  EXPECT_EQ(p.type, e.type);
  std::vector<double> major, minor;
  for (const DegenerateRay& r : p.rays) {
    EXPECT_TRUE(r.separatrix);
    (r.field == EigenField::kMajor ? major : minor).push_back(r.angle);
  }
  ASSERT_EQ(major.size(), e.major.size());
  ASSERT_EQ(minor.size(), e.minor.size());
  for (double want : e.major) {
    double best = 1e9;
    for (double got : major) best = std::min(best, angle_gap(got, want + phi));
    EXPECT_LT(best, 1e-12) << "major ray " << want << " rotated by " << phi;
  }
  for (double want : e.minor) {
    double best = 1e9;
    for (double got : minor) best = std::min(best, angle_gap(got, want + phi));
    EXPECT_LT(best, 1e-12) << "minor ray " << want << " rotated by " << phi;
  }
}

constexpr double kPi = std::numbers::pi;

TEST(DegeneratePoints, WedgeRotatedAndTranslated) {
  // α = x, β = y: g(θ) = −sin θ → θ = 0 major, θ = π minor.
  const Expected wedge{+1, DegenerateType::kWedge, {0}, {kPi}};
  for (double phi : {0.0, 0.3, 1.1, 2.0, -0.7}) check(wedge, {0.123, -0.217}, phi);
}

TEST(DegeneratePoints, TrisectorRotatedAndTranslated) {
  // α = x, β = −y: g(θ) = −sin 3θ; major where cos 3θ > 0.
  const Expected tri{
      -1, DegenerateType::kTrisector, {0, 2 * kPi / 3, 4 * kPi / 3}, {kPi / 3, kPi, 5 * kPi / 3}};
  for (double phi : {0.0, 0.25, 0.9, 2.5}) check(tri, {-0.31, 0.402}, phi);
}

TEST(DegeneratePoints, WedgeWithThreeRootsHasParabolicRays) {
  // α = 0.5x − y, β = −0.1x + 0.4y: δ = 0.2 − 0.1 = 0.1 > 0, a wedge whose g(θ) has three roots
  // in [0, π) (0.407, 1.371, 3.025), so six rays. The oracle below finds them by bisection on a
  // fine grid and applies the rules of degenerate_points.h written out here: field by the sign
  // of α cos 2θ + β sin 2θ, separatrix where k(θ) = δ / (2(α² + β²)) − 1 < 0.
  const double a = 0.5, b = -1.0, c = -0.1, d = 0.4, delta = a * d - b * c;
  const auto alpha = [&](double t) { return a * std::cos(t) + b * std::sin(t); };
  const auto beta = [&](double t) { return c * std::cos(t) + d * std::sin(t); };
  const auto g = [&](double t) { return beta(t) * std::cos(2 * t) - alpha(t) * std::sin(2 * t); };
  struct Ray {
    double angle;
    EigenField field;
    bool separatrix;
  };
  std::vector<Ray> expected;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    double lo = 2 * kPi * i / n, hi = 2 * kPi * (i + 1) / n;
    if ((g(lo) < 0) == (g(hi) < 0)) continue;
    for (int k = 0; k < 80; ++k) {
      const double mid = 0.5 * (lo + hi);
      ((g(lo) < 0) == (g(mid) < 0) ? lo : hi) = mid;
    }
    const double t = 0.5 * (lo + hi);
    const bool major = alpha(t) * std::cos(2 * t) + beta(t) * std::sin(2 * t) > 0;
    const double k = delta / (2 * (alpha(t) * alpha(t) + beta(t) * beta(t))) - 1;
    expected.push_back({t, major ? EigenField::kMajor : EigenField::kMinor, k < 0});
  }
  ASSERT_EQ(expected.size(), 6u);
  int parabolic[2] = {0, 0}, separatrices[2] = {0, 0};
  for (const Ray& r : expected) (r.separatrix ? separatrices : parabolic)[int(r.field)] += 1;
  ASSERT_EQ(separatrices[0], 2);  // the rule of the header: per field two separatrices
  ASSERT_EQ(separatrices[1], 2);
  ASSERT_EQ(parabolic[0], 1);  // and one parabolic ray
  ASSERT_EQ(parabolic[1], 1);

  const DegeneratePoint p = classify_degenerate_point({0, 0}, a, b, c, d);
  EXPECT_EQ(p.type, DegenerateType::kWedge);
  ASSERT_EQ(p.rays.size(), 6u);
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_NEAR(p.rays[i].angle, expected[i].angle, 1e-9) << i;
    EXPECT_EQ(p.rays[i].field, expected[i].field) << i;
    EXPECT_EQ(p.rays[i].separatrix, expected[i].separatrix) << i;
  }
}

TEST(DegeneratePoints, OnAMeshVertexOrEdgeFoundOnce) {
  // Grid step 2/8 = 0.25 from −1: (0.25, −0.5) is a vertex, (0.375, −0.5) an edge midpoint,
  // (0.375, −0.375) lies on a diagonal.
  for (Vec2 centre : {Vec2{0.25, -0.5}, Vec2{0.375, -0.5}, Vec2{0.375, -0.375}}) {
    for (double s : {1.0, -1.0}) {
      const TensorField2 f =
          grid_field(9, -1, -1, 2.0, [&](Vec2 q) { return rotated_linear(q, centre, 0.4, s); });
      const DegenerateSearch found = find_degenerate_points(f);
      ASSERT_EQ(found.points.size(), 1u) << centre.x << "," << centre.y;
      EXPECT_NEAR(found.points[0].position.x, centre.x, 1e-12);
      EXPECT_NEAR(found.points[0].position.y, centre.y, 1e-12);
      EXPECT_EQ(found.points[0].type, s > 0 ? DegenerateType::kWedge : DegenerateType::kTrisector);
    }
  }
}

TEST(DegeneratePoints, HigherDimensionalElementsAreReported) {
  // Isotropic everywhere left of x = 0 (α = β = 0), anisotropic to the right: whole triangles
  // and edges are degenerate, and no isolated point is invented inside them.
  const TensorField2 f = testing::grid_field(9, -1, -1, 2.0, [](Vec2 q) {
    const double a = std::max(0.0, q.x);
    return SymTensor2{1 + a, 0.5 * a, 1 - a};
  });
  const DegenerateSearch found = find_degenerate_points(f);
  int triangles = 0;
  for (const auto& e : found.elements) triangles += e.kind == DegenerateElement::Kind::kTriangle;
  EXPECT_EQ(triangles, 2 * 4 * 8);  // the left half of the 8×8 squares
  for (const DegeneratePoint& p : found.points) EXPECT_GE(p.position.x, -1e-12);
}

TEST(DegeneratePoints, DegenerateLinesAreReportedAsEdges) {
  // α = x, β = x/2: isotropic exactly on the line x = 0, which runs along mesh edges.
  const TensorField2 f = testing::grid_field(9, -1, -1, 2.0, [](Vec2 q) {
    return SymTensor2{1 + q.x, 0.5 * q.x, 1 - q.x};
  });
  const DegenerateSearch found = find_degenerate_points(f);
  EXPECT_TRUE(found.points.empty());
  ASSERT_EQ(found.elements.size(), 8u);  // the 8 vertical edges on x = 0
  for (const auto& e : found.elements) {
    EXPECT_EQ(e.kind, DegenerateElement::Kind::kEdge);
    EXPECT_NEAR(f.mesh.points[e.vertices[0]].x, 0, 1e-15);
    EXPECT_NEAR(f.mesh.points[e.vertices[1]].x, 0, 1e-15);
  }
}

TEST(DegeneratePoints, UnstableWhenDeltaVanishes) {
  const DegeneratePoint p = classify_degenerate_point({0, 0}, 1.0, 2.0, 0.5, 1.0);  // δ = 0
  EXPECT_EQ(p.type, DegenerateType::kUnstable);
}

}  // namespace
}  // namespace tl
