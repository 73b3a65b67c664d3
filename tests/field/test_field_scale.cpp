// The field scale (field_scale.h) against closed-form answers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "common/grid_field.h"
#include "core/error.h"
#include "field/field_scale.h"
#include "field/invariants.h"

namespace tl {
namespace {

// The worked example of the header: T = diag(2, −2) everywhere.
TEST(FieldScale, UniformTensorGivesItsMagnitudeAndAFiftiethOfIt) {
  const TensorField2 f = testing::grid_field(9, {0, 0}, {1, 1}, [](Vec2) {
    return SymTensor2{2, 0, -2};
  });
  const FieldScale s = resolve_field_scale(f, {});
  EXPECT_DOUBLE_EQ(s.lambda_ref, 2.0);
  EXPECT_DOUBLE_EQ(s.relative_shear_constant, 0.1);
  EXPECT_TRUE(s.lambda_ref_auto && s.relative_shear_auto);
  const Invariants inv =
      compute_invariants(eigen_decompose(SymTensor2{2, 0, -2}), s.relative_shear_constant);
  EXPECT_NEAR(inv.tau_r, 4 / std::sqrt(8.01), 1e-12);
  // λ̂ = ±1 in the mapping.
  EigenvalueMapping m;
  m.lambda_ref = s.lambda_ref;
  EXPECT_NEAR(m(2.0), 1 + 0.8 * std::tanh(1.0), 1e-15);
}

// T = x·I on [0, 1]²: ‖T‖ = x is uniform over the area, so its 95th percentile is 0.95 — also on
// a mesh graded towards x = 1, where a plain percentile over the vertices is pulled up.
TEST(FieldScale, PercentileIsAreaWeighted) {
  const auto iso = [](Vec2 p) { return SymTensor2{p.x, 0, p.x}; };
  EXPECT_NEAR(resolve_field_scale(testing::grid_field(201, {0, 0}, {1, 1}, iso), {}).lambda_ref,
              0.95, 0.006);
  TensorField2 graded = testing::grid_field(101, {0, 0}, {1, 1}, iso);
  for (std::size_t i = 0; i < graded.mesh.points.size(); ++i) {
    Vec2& p = graded.mesh.points[i];
    p.x = 1 - (1 - p.x) * (1 - p.x) * (1 - p.x);  // vertices crowd towards x = 1
    graded.tensors[i] = iso(p);
  }
  EXPECT_NEAR(resolve_field_scale(graded, {}).lambda_ref, 0.95, 0.01);
  std::vector<double> x;
  for (const Vec2& p : graded.mesh.points) x.push_back(p.x);
  std::sort(x.begin(), x.end());
  EXPECT_GT(x[x.size() * 95 / 100], 0.999);  // what an unweighted percentile would give
}

// A few huge values (a singular load point) do not move the scale; the maximum would.
TEST(FieldScale, SingularSpotDoesNotSetTheScale) {
  const TensorField2 f = testing::grid_field(101, {0, 0}, {1, 1}, [](Vec2 p) {
    const double r = std::hypot(p.x - 0.5, p.y - 0.5);
    return r < 0.03 ? SymTensor2{1e6, 0, -1e6} : SymTensor2{1, 0, 0};
  });
  EXPECT_DOUBLE_EQ(resolve_field_scale(f, {}).lambda_ref, 1.0);
}

TEST(FieldScale, GivenValuesAreKeptAndCheckedWithAPlace) {
  const TensorField2 f = testing::grid_field(5, {0, 0}, {1, 1}, [](Vec2) {
    return SymTensor2{3, 0, 1};
  });
  FieldScaleParams given;
  given.lambda_ref = 250;
  FieldScale s = resolve_field_scale(f, given);
  EXPECT_EQ(s.lambda_ref, 250);
  EXPECT_EQ(s.relative_shear_constant, 12.5);  // still 5 % of λ_ref
  EXPECT_FALSE(s.lambda_ref_auto);
  given.relative_shear_constant = 7;
  s = resolve_field_scale(f, given);
  EXPECT_EQ(s.relative_shear_constant, 7);
  given.lambda_ref = -1;
  try {
    resolve_field_scale(f, given);
    FAIL() << "a negative lambda_ref was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("field.lambda_ref"), std::string::npos) << e.what();
  }
  const TensorField2 zero = testing::grid_field(5, {0, 0}, {1, 1}, [](Vec2) {
    return SymTensor2{0, 0, 0};
  });
  EXPECT_THROW(resolve_field_scale(zero, {}), InputError);
}

}  // namespace
}  // namespace tl

namespace tl {
namespace {

// scaled_field (what the segmentation decides on): every value divided by λ_ref and rounded to
// float, A too. An odd number of vertices, because GCC 12.2's vectorizer dropped the float
// rounding of some lanes (the loop's remainder at -O3, xx and xy of every tensor at -O2) until
// the rounding went through a volatile float.
bool is_a_float(double v) {
  volatile float f = static_cast<float>(v);  // volatile: the same vectorizer must not skip it
  return static_cast<double>(f) == v;
}

TEST(FieldScale, ScaledFieldIsTheFieldOverLambdaRefRoundedToFloat) {
  for (std::size_t n : {1u, 2u, 3u, 5u, 9409u}) {
    TensorField2 f;
    for (std::size_t i = 0; i < n; ++i) {
      const double x = 0.1 * static_cast<double>(i + 1);
      f.mesh.points.push_back({x, 0});
      f.tensors.push_back({0.3 + x, 0.2 / x, -0.7 * x});
    }
    const FieldScale scale{0.26771674996441297, 0.013385837498220648, false, false};
    const ScaledField s = scaled_field(f, scale);
    EXPECT_EQ(s.relative_shear_constant, static_cast<double>(static_cast<float>(0.05)));
    for (std::size_t i = 0; i < n; ++i) {
      const SymTensor2 &t = f.tensors[i], &u = s.field.tensors[i];
      for (const auto& [raw, scaled] : {std::pair{t.xx, u.xx}, {t.xy, u.xy}, {t.yy, u.yy}}) {
        EXPECT_TRUE(is_a_float(scaled)) << n << " vertex " << i;
        EXPECT_NEAR(scaled, raw / scale.lambda_ref, 6e-8 * std::abs(raw / scale.lambda_ref));
      }
    }
  }
}

}  // namespace
}  // namespace tl
