// The engineers' scalars of field/scalar.h against their textbook formulas on closed-form plane
// stress states: the component form of von Mises (no eigenvalues), Tresca from hand-computed
// principal stresses with σ3 = 0, and the signs of the signed ones in tension, compression and
// shear; every scalar is invariant under a rotation of the tensor and scales by c^power.
#include <gtest/gtest.h>

#include <cmath>

#include "field/scalar.h"

namespace tl {
namespace {

double value(Scalar s, double xx, double xy, double yy) {
  return scalar_value(s, SymTensor2{xx, xy, yy}, 1.0);
}

// σ' = R σ Rᵀ for a rotation by `angle`.
SymTensor2 rotated(const SymTensor2& t, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  return {c * c * t.xx - 2 * c * s * t.xy + s * s * t.yy,
          c * s * (t.xx - t.yy) + (c * c - s * s) * t.xy,
          s * s * t.xx + 2 * c * s * t.xy + c * c * t.yy};
}

TEST(Scalars, VonMisesIsTheComponentFormula) {
  // √(σxx² − σxx σyy + σyy² + 3 τxy²): plane stress, written without eigenvalues.
  for (const SymTensor2 t : {SymTensor2{120, 35, -40}, SymTensor2{-80, -10, -200},
                             SymTensor2{0, 50, 0}, SymTensor2{7, 0, 7}}) {
    const double expected = std::sqrt(t.xx * t.xx - t.xx * t.yy + t.yy * t.yy + 3 * t.xy * t.xy);
    EXPECT_NEAR(scalar_value(Scalar::kVonMises, t, 1.0), expected, 1e-12 * (1 + expected));
  }
  EXPECT_NEAR(value(Scalar::kVonMises, 0, 50, 0), std::sqrt(3.0) * 50, 1e-12);  // pure shear
  EXPECT_NEAR(value(Scalar::kVonMises, 100, 0, 100), 100, 1e-12);               // equibiaxial
  EXPECT_NEAR(value(Scalar::kVonMises, -100, 0, 0), 100, 1e-12);                // never negative
}

TEST(Scalars, TrescaComparesWithTheOutOfPlaneZero) {
  // Principal stresses by hand: (100, 50) → σ1 − σ3 = 100; (100, −50) → σ1 − σ2 = 150;
  // (−30, −90) → σ3 − σ2 = 90; pure shear 50 → 100.
  EXPECT_NEAR(value(Scalar::kTresca, 100, 0, 50), 100, 1e-12);
  EXPECT_NEAR(value(Scalar::kTresca, 100, 0, -50), 150, 1e-12);
  EXPECT_NEAR(value(Scalar::kTresca, -30, 0, -90), 90, 1e-12);
  EXPECT_NEAR(value(Scalar::kTresca, 0, 50, 0), 100, 1e-12);
  // Off-axis: xx = 40, yy = −20, xy = 40 → centre 10, radius √(30² + 40²) = 50: σ = 60, −40.
  EXPECT_NEAR(value(Scalar::kTresca, 40, 40, -20), 100, 1e-12);
  EXPECT_NEAR(value(Scalar::kTresca, 80, 40, 20), 100, 1e-12);  // σ = 100, 0
}

TEST(Scalars, SignedScalarsKeepTheSignOfTheStress) {
  // Uniaxial compression −100: the largest principal stress is 0, the largest |σ| is −100.
  EXPECT_NEAR(value(Scalar::kMaxPrincipal, -100, 0, 0), 0, 1e-12);
  EXPECT_NEAR(value(Scalar::kMaxAbsPrincipal, -100, 0, 0), -100, 1e-12);
  EXPECT_NEAR(value(Scalar::kHydrostatic, -100, 0, 0), -50, 1e-12);
  // All compressed (−30, −90): λ1 = −30 is negative, the largest |σ| −90.
  EXPECT_NEAR(value(Scalar::kMaxPrincipal, -30, 0, -90), -30, 1e-12);
  EXPECT_NEAR(value(Scalar::kMaxAbsPrincipal, -30, 0, -90), -90, 1e-12);
  // Tension dominating (100, −50): +100.
  EXPECT_NEAR(value(Scalar::kMaxAbsPrincipal, 100, 0, -50), 100, 1e-12);
  EXPECT_NEAR(value(Scalar::kHydrostatic, 100, 0, -50), 25, 1e-12);
  // Off-axis σ = 60, −40 (see Tresca): mean 10.
  EXPECT_NEAR(value(Scalar::kMaxPrincipal, 40, 40, -20), 60, 1e-12);
  EXPECT_NEAR(value(Scalar::kHydrostatic, 40, 40, -20), 10, 1e-12);
  EXPECT_TRUE(is_signed(Scalar::kMaxAbsPrincipal));
  EXPECT_TRUE(is_signed(Scalar::kHydrostatic));
  EXPECT_FALSE(is_signed(Scalar::kVonMises));
  EXPECT_FALSE(is_signed(Scalar::kTresca));
}

TEST(Scalars, EveryScalarIsRotationInvariantAndScalesByItsPower) {
  const SymTensor2 t{120, 35, -40};
  for (const std::string& name : scalar_names()) {
    Scalar s;
    ASSERT_TRUE(parse_scalar(name, s)) << name;
    EXPECT_EQ(to_string(s), name);
    const double v = scalar_value(s, t, 1.0);
    for (double angle : {0.3, 1.1, 2.9})
      EXPECT_NEAR(scalar_value(s, rotated(t, angle), 1.0), v, 1e-9 * (1 + std::abs(v)))
          << name << " at " << angle;
    if (s == Scalar::kTauR) continue;  // depends on A relative to the stresses
    const double c = 1e6;              // MPa to Pa
    EXPECT_NEAR(scalar_value(s, SymTensor2{c * t.xx, c * t.xy, c * t.yy}, 1.0),
                std::pow(c, stress_power(s)) * v,
                1e-9 * std::pow(c, stress_power(s)) * (1 + std::abs(v)))
        << name;
  }
  Scalar unknown;
  EXPECT_FALSE(parse_scalar("vonmises", unknown));
}

}  // namespace
}  // namespace tl
