// Tensorlines against fields with known integral curves: circles (major) and rays (minor).
#include <gtest/gtest.h>

#include <cmath>

#include "analytic_fields.h"
#include "topology/tensorline.h"

namespace tl {
namespace {

using testing::FunctionSource;

const FunctionSource& annulus() {
  static const FunctionSource source(testing::circular, [](Vec2 p) {
    const double r = std::hypot(p.x, p.y);
    return r >= 0.2 && r <= 1.0;
  });
  return source;
}

double max_radius_error(const Tensorline& line, double r0) {
  double worst = 0;
  for (const Vec2& p : line.points) worst = std::max(worst, std::abs(std::hypot(p.x, p.y) - r0));
  return worst;
}

TensorlineParams params_with(double tolerance) {
  TensorlineParams p;
  p.tolerance = tolerance;
  p.initial_step = 0.01;
  p.max_step = 0.25;
  p.min_step = 1e-12;
  p.snap_radius = 1e-3;
  p.closing_radius = 1e-3;
  p.max_length = 20;
  return p;
}

TEST(Tensorline, MajorLinesAreCirclesAndClose) {
  const std::vector<DegeneratePoint> none;
  double previous_error = 1e9;
  for (double tol : {1e-5, 1e-6, 1e-7, 1e-8}) {
    const TensorlineTracer tracer(annulus(), none, params_with(tol));
    const Tensorline line = tracer.trace({0.5, 0}, {0, 1}, EigenField::kMajor);
    EXPECT_EQ(line.stop, StopReason::kClosedOrbit) << to_string(line.stop);
    EXPECT_NEAR(line.length, 2 * M_PI * 0.5, 0.2);  // one revolution, not several
    const double err = max_radius_error(line, 0.5);
    // `tolerance` bounds the local error of a step; over a revolution it adds up to a few.
    EXPECT_LT(err, 5 * tol) << "tolerance " << tol;
    EXPECT_LT(err, previous_error) << "error must shrink with the tolerance";
    previous_error = err;
    // Counter-clockwise from (0.5, 0) heading +y: the second point has y > 0.
    EXPECT_GT(line.points[1].y, 0);
  }
}

TEST(Tensorline, MinorLinesAreRaysClippedAtTheBoundary) {
  const std::vector<DegeneratePoint> none;
  const TensorlineTracer tracer(annulus(), none, params_with(1e-8));
  const Vec2 dir{std::cos(0.7), std::sin(0.7)};
  const Tensorline out = tracer.trace({0.5 * dir.x, 0.5 * dir.y}, dir, EigenField::kMinor);
  EXPECT_EQ(out.stop, StopReason::kBoundary);
  const Vec2 end = out.points.back();
  EXPECT_NEAR(std::hypot(end.x, end.y), 1.0, 1e-9);
  for (const Vec2& p : out.points) EXPECT_NEAR(cross(dir, p), 0.0, 1e-9);
  // Inwards (the direction given is flipped): ends on the inner circle.
  const Tensorline in = tracer.trace({0.5 * dir.x, 0.5 * dir.y}, -1.0 * dir, EigenField::kMinor);
  EXPECT_EQ(in.stop, StopReason::kBoundary);
  EXPECT_NEAR(std::hypot(in.points.back().x, in.points.back().y), 0.2, 1e-9);
}

TEST(Tensorline, SnapsToADegeneratePoint) {
  // A wedge at the origin (α = x, β = y): its major separatrix leaves along +x, so a minor
  // line... simpler: the minor line through (−0.5, 0) along the x axis runs into the point.
  const FunctionSource wedge(
      [](Vec2 q) {
        return testing::rotated_linear(q, {0, 0}, 0, 1.0);
      },
      [](Vec2 q) { return std::abs(q.x) <= 1 && std::abs(q.y) <= 1; });
  DegeneratePoint p;
  p.position = {0, 0};
  const std::vector<DegeneratePoint> points = {p};
  TensorlineParams params = params_with(1e-7);
  params.snap_radius = 0.02;
  params.min_relative_shear = 1e-6;
  const TensorlineTracer tracer(wedge, points, params);
  const Tensorline line = tracer.trace({-0.5, 0}, {1, 0}, EigenField::kMinor);
  EXPECT_EQ(line.stop, StopReason::kDegeneratePoint) << to_string(line.stop);
  EXPECT_EQ(line.degenerate_point, 0);
  EXPECT_EQ(line.points.back().x, 0.0);
  EXPECT_EQ(line.points.back().y, 0.0);
}

TEST(Tensorline, StopsWhereTheFieldTurnsIsotropic) {
  const FunctionSource fading(
      [](Vec2 q) {
        const double a = std::max(0.0, 0.5 - q.x);
        return SymTensor2{1 + a, 0, 1 - a};
      },
      [](Vec2 q) { return std::abs(q.x) <= 1 && std::abs(q.y) <= 1; });
  const std::vector<DegeneratePoint> none;
  const TensorlineTracer tracer(fading, none, params_with(1e-7));
  const Tensorline line = tracer.trace({0, 0}, {1, 0}, EigenField::kMajor);
  EXPECT_EQ(line.stop, StopReason::kLowAnisotropy);
  EXPECT_NEAR(line.points.back().x, 0.5, 1e-3);  // τ_R = 1e-4 at x ≈ 0.5 − 7e-5
}

TEST(Tensorline, LengthAndStepCapsCannotBeBypassed) {
  const std::vector<DegeneratePoint> none;
  TensorlineParams params = params_with(1e-6);
  params.max_length = 1.0;
  params.closing_radius = 1e-12;  // never closes: the length cap must stop it
  const TensorlineTracer tracer(annulus(), none, params);
  const Tensorline line = tracer.trace({0.5, 0}, {0, 1}, EigenField::kMajor);
  EXPECT_EQ(line.stop, StopReason::kLengthCap);
  EXPECT_LT(line.length, 1.2);
  params.max_steps = 2'000'000'000;
  EXPECT_EQ(TensorlineTracer(annulus(), none, params).params().max_steps,
            TensorlineParams::kHardMaxSteps);
}

}  // namespace
}  // namespace tl
