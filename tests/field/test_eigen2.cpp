// Closed-form 2×2 eigen analysis against Eigen's iterative solver, invariants against their
// definitions, and the eigenvalue mapping F (Eq. 2).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <random>

#include "core/error.h"
#include "field/eigen2.h"
#include "field/invariants.h"

namespace tl {
namespace {

void expect_matches_eigen(const SymTensor2& t, double tol) {
  Eigen::Matrix2d m;
  m << t.xx, t.xy, t.xy, t.yy;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> ref(m);  // ascending eigenvalues
  const Eigen2 e = eigen_decompose(t);
  const double scale = std::max(1.0, m.norm());
  EXPECT_NEAR(e.lambda1, ref.eigenvalues()(1), tol * scale);
  EXPECT_NEAR(e.lambda2, ref.eigenvalues()(0), tol * scale);
  EXPECT_GE(e.lambda1, e.lambda2);
  // Unit, orthogonal, and T·v = λ·v.
  EXPECT_NEAR(length(e.major), 1.0, 1e-15);
  EXPECT_NEAR(dot(e.major, e.minor), 0.0, 1e-15);
  const Vec2 tv{t.xx * e.major.x + t.xy * e.major.y, t.xy * e.major.x + t.yy * e.major.y};
  EXPECT_NEAR(tv.x, e.lambda1 * e.major.x, tol * scale);
  EXPECT_NEAR(tv.y, e.lambda1 * e.major.y, tol * scale);
}

TEST(Eigen2, WorkedExample) {
  const Eigen2 e = eigen_decompose({3, 1, 3});
  EXPECT_DOUBLE_EQ(e.lambda1, 4);
  EXPECT_DOUBLE_EQ(e.lambda2, 2);
  EXPECT_NEAR(std::abs(e.major.x), std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(e.major.x * e.major.y, 0.5, 1e-15);
}

TEST(Eigen2, MatchesEigenOnRandomTensors) {
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> u(-10, 10);
  for (int i = 0; i < 10000; ++i) expect_matches_eigen({u(rng), u(rng), u(rng)}, 1e-12);
}

TEST(Eigen2, StableNearIsotropic) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < 10000; ++i) {
    const double m = u(rng) * 100, eps = std::pow(10.0, -4 - 10 * std::abs(u(rng)));
    const SymTensor2 t{m + eps * u(rng), eps * u(rng), m + eps * u(rng)};
    const Eigen2 e = eigen_decompose(t);
    // The gap is exact to rounding of the inputs: 2·hypot(α, β).
    EXPECT_NEAR(e.lambda1 - e.lambda2, 2 * std::hypot(t.alpha(), t.beta()),
                1e-13 * std::abs(m) + 1e-300);
    expect_matches_eigen(t, 1e-12);
    // The eigenvector is still a true eigenvector of the deviator (relative to the gap).
    const double a = t.alpha(), b = t.beta(), r = std::hypot(a, b);
    if (r > 0) {
      const Vec2 dv{a * e.major.x + b * e.major.y, b * e.major.x - a * e.major.y};
      EXPECT_NEAR(dv.x, r * e.major.x, 1e-12 * r);
      EXPECT_NEAR(dv.y, r * e.major.y, 1e-12 * r);
    }
  }
}

TEST(Eigen2, ExactlyIsotropicIsFlagged) {
  const Eigen2 e = eigen_decompose({2, 0, 2});
  EXPECT_TRUE(e.isotropic);
  EXPECT_EQ(e.lambda1, 2);
  EXPECT_EQ(e.lambda2, 2);
  EXPECT_FALSE(eigen_decompose({2, 1e-300, 2}).isotropic);
}

// The renderer's trigonometry-free analysis: the worked example of eigen2.h exactly, and the
// same eigenvalues and eigenvectors (orientation included) as eigen_decompose to a few ulps,
// also on the branch cut of atan2 (β = ±0, α < 0), near isotropy and on the axes.
TEST(Eigen2Fast, WorkedExample) {
  const Eigen2 e = eigen_decompose_fast({3, 1, 3});
  EXPECT_EQ(e.lambda1, 4);
  EXPECT_EQ(e.lambda2, 2);
  EXPECT_EQ(e.major.x, std::sqrt(0.5));
  EXPECT_NEAR(e.major.y, std::sqrt(0.5), 2.3e-16);  // one ulp
}

void expect_same_analysis(const SymTensor2& t) {
  const Eigen2 a = eigen_decompose(t), b = eigen_decompose_fast(t);
  const double scale = std::max({std::abs(a.lambda1), std::abs(a.lambda2), 1e-300});
  EXPECT_NEAR(b.lambda1, a.lambda1, 1e-15 * scale) << t.xx << " " << t.xy << " " << t.yy;
  EXPECT_NEAR(b.lambda2, a.lambda2, 1e-15 * scale) << t.xx << " " << t.xy << " " << t.yy;
  EXPECT_EQ(b.isotropic, a.isotropic);
  EXPECT_NEAR(b.major.x, a.major.x, 1e-15) << t.xx << " " << t.xy << " " << t.yy;
  EXPECT_NEAR(b.major.y, a.major.y, 1e-15) << t.xx << " " << t.xy << " " << t.yy;
  EXPECT_EQ(b.minor.x, -b.major.y);
  EXPECT_EQ(b.minor.y, b.major.x);
  EXPECT_NEAR(length(b.major), 1.0, 4e-16);
}

TEST(Eigen2Fast, AgreesWithTheTrigonometricAnalysis) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-10, 10);
  for (int i = 0; i < 20000; ++i) expect_same_analysis({u(rng), u(rng), u(rng)});
  for (const SymTensor2& t : std::initializer_list<SymTensor2>{{2, 0, 2},
                                                               {1, 0, 3},
                                                               {1, -0.0, 3},
                                                               {3, 0, 1},
                                                               {0, 1, 0},
                                                               {0, -1, 0},
                                                               {1, 1e-300, 3},
                                                               {1, -1e-300, 3},
                                                               {3, 1e-300, 1},
                                                               {2, 1e-12, 2},
                                                               {-1, 0.5, -1}})
    expect_same_analysis(t);
}

TEST(Invariants, Definitions) {
  const Eigen2 e = eigen_decompose({5, 2, -1});
  const double A = 0.7;
  const Invariants inv = compute_invariants(e, A);
  EXPECT_NEAR(inv.tau, e.lambda1 - e.lambda2, 1e-14);
  EXPECT_NEAR(
      inv.tau_r,
      (e.lambda1 - e.lambda2) / std::sqrt(e.lambda1 * e.lambda1 + e.lambda2 * e.lambda2 + A * A),
      1e-14);
  EXPECT_NEAR(inv.det, 5 * -1 - 4, 1e-12);
  EXPECT_NEAR(inv.trace, 4, 1e-14);
  // τ_R of an isotropic tensor is 0, of a pure shear of large magnitude → √2.
  EXPECT_EQ(compute_invariants(eigen_decompose({3, 0, 3}), 1).tau_r, 0);
  EXPECT_NEAR(compute_invariants(eigen_decompose({0, 1e6, 0}), 1).tau_r, std::sqrt(2.0), 1e-9);
}

TEST(EigenvalueMapping, TanhAndLimits) {
  const EigenvalueMapping F{1.0, 0.5};
  EXPECT_DOUBLE_EQ(F(0), 1.0);
  EXPECT_NEAR(F(1), 1.0 + 0.5 * std::tanh(1.0), 1e-15);
  EXPECT_LT(F(-2), F(0));  // compression maps below expansion
  EXPECT_NEAR(F(50), 1.5, 1e-12);
  EXPECT_NEAR(F(-50), 0.5, 1e-12);
  EXPECT_NO_THROW(F.validate("mapping"));
  EXPECT_THROW((EigenvalueMapping{0.5, 0.5}.validate("mapping")), InputError);
  EXPECT_THROW((EigenvalueMapping{1, NAN}.validate("mapping")), InputError);
  EXPECT_THROW(validate_relative_shear_constant(0, "A"), InputError);
  EXPECT_NO_THROW(validate_relative_shear_constant(1, "A"));
}

}  // namespace
}  // namespace tl
