// Evenly spaced tensorlines (even_tensorlines.h) on closed-form fields: the worked example of the
// header (straight lines d_sep apart), a circular field (circles d_sep apart, never crossing), and
// the spacing and crossing measures against lines whose answers are known.
#include <gtest/gtest.h>

#include <cmath>

#include "topology/analytic_fields.h"
#include "topology/even_tensorlines.h"

namespace tl {
namespace {

TensorlineParams tracer() {
  TensorlineParams p;
  p.tolerance = 1e-7, p.initial_step = 1e-3, p.max_step = 5e-3, p.min_step = 1e-10;
  p.snap_radius = 1e-3, p.closing_radius = 1e-3;
  return p;
}

Box2 unit_box() {
  Box2 b;
  b.add({0, 0}), b.add({1, 1});
  return b;
}

bool in_unit_square(Vec2 p) {
  return p.x >= 0 && p.x <= 1 && p.y >= 0 && p.y <= 1;
}

TEST(EvenTensorlines, ConstantFieldGivesStraightLinesDsepApart) {
  const testing::FunctionSource source([](Vec2) { return SymTensor2{2, 0, 1}; }, in_unit_square);
  EvenTensorlineParams even;
  even.separation = 0.1;
  for (EigenField f : {EigenField::kMajor, EigenField::kMinor}) {
    const auto lines = evenly_spaced_tensorlines(source, {}, tracer(), f, unit_box(), even);
    ASSERT_EQ(lines.size(), 10u) << to_string(f);
    std::vector<double> offsets;
    for (const Tensorline& l : lines) {
      ASSERT_GE(l.points.size(), 2u);
      // Major along x (constant y), minor along y; from one side of the square to the other.
      const double across = f == EigenField::kMajor ? l.points[0].y : l.points[0].x;
      for (const Vec2& p : l.points) EXPECT_NEAR(f == EigenField::kMajor ? p.y : p.x, across, 1e-9);
      EXPECT_NEAR(l.length, 1.0, 1e-9);
      offsets.push_back(across);
    }
    std::sort(offsets.begin(), offsets.end());
    for (std::size_t i = 0; i < offsets.size(); ++i)
      EXPECT_NEAR(offsets[i], 0.05 + 0.1 * static_cast<double>(i), 1e-9);
    EXPECT_DOUBLE_EQ(fraction_spaced_within(lines, 0.1, 0.99, 1.01), 1.0);
    EXPECT_FALSE(any_lines_cross(lines));
  }
}

TEST(EvenTensorlines, CircularFieldGivesConcentricCirclesThatNeverCross) {
  // Major field tangent to circles around the origin, on the annulus 0.2 ≤ r ≤ 1.
  const testing::FunctionSource source(testing::circular, [](Vec2 p) {
    const double r = std::hypot(p.x, p.y);
    return r >= 0.2 && r <= 1;
  });
  Box2 box;
  box.add({-1, -1}), box.add({1, 1});
  EvenTensorlineParams even;
  even.separation = 0.1;
  const auto lines = evenly_spaced_tensorlines(source, {}, tracer(), EigenField::kMajor, box, even);
  ASSERT_GE(lines.size(), 6u);
  for (const Tensorline& l : lines) {
    // Every point of a line on one circle (a tensorline of this field is a circle).
    const double r0 = length(l.points.front());
    for (const Vec2& p : l.points) EXPECT_NEAR(length(p), r0, 1e-5);
  }
  EXPECT_FALSE(any_lines_cross(lines));
  EXPECT_GE(fraction_spaced_within(lines, 0.1, 0.5, 2), 0.9);
  // The minor field is radial: straight spokes, which converge towards the centre and stop
  // d_test from each other, so none crosses another either.
  const auto spokes =
      evenly_spaced_tensorlines(source, {}, tracer(), EigenField::kMinor, box, even);
  EXPECT_FALSE(any_lines_cross(spokes));
  EXPECT_GE(fraction_spaced_within(spokes, 0.1, 0.5, 2), 0.9);
}

TEST(EvenTensorlines, MeasuresOnKnownLines) {
  const auto line = [](Vec2 a, Vec2 b) {
    Tensorline l;
    l.points = {a, b};
    return l;
  };
  // Two parallel lines 0.1 apart: all spaced within [0.5, 2] · 0.1, within [0.5, 2] · 0.3 none.
  const std::vector<Tensorline> parallel = {line({0, 0}, {1, 0}), line({0, 0.1}, {1, 0.1})};
  EXPECT_DOUBLE_EQ(fraction_spaced_within(parallel, 0.1, 0.5, 2), 1.0);
  EXPECT_DOUBLE_EQ(fraction_spaced_within(parallel, 0.3, 0.5, 2), 0.0);
  EXPECT_FALSE(any_lines_cross(parallel));
  EXPECT_TRUE(any_lines_cross({line({0, 0}, {1, 1}), line({0, 1}, {1, 0})}));
}

TEST(EvenTensorlines, RefusesImpossibleParameters) {
  const testing::FunctionSource source([](Vec2) { return SymTensor2{2, 0, 1}; }, in_unit_square);
  EvenTensorlineParams even;
  EXPECT_THROW(
      evenly_spaced_tensorlines(source, {}, tracer(), EigenField::kMajor, unit_box(), even),
      std::invalid_argument);  // separation 0
  even.separation = 1e-6;
  EXPECT_THROW(
      evenly_spaced_tensorlines(source, {}, tracer(), EigenField::kMajor, unit_box(), even),
      std::invalid_argument);
}

}  // namespace
}  // namespace tl
