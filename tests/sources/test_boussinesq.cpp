// The Boussinesq solution against the physics it must satisfy, and against an independent
// route (Hooke's law applied to the closed-form displacement field).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/error.h"
#include "field/eigen2.h"
#include "sources/boussinesq.h"
#include "sources/cube_load.h"
#include "sources/plane_cut.h"

namespace tl {
namespace {

constexpr double kP = 1.3, kNu = 0.27;

double component(const Stress3& s, int i, int j) {
  const double m[3][3] = {{s.xx, s.xy, s.xz}, {s.xy, s.yy, s.yz}, {s.xz, s.yz, s.zz}};
  return m[i][j];
}
double norm(const Stress3& s) {
  double n = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) n += component(s, i, j) * component(s, i, j);
  return std::sqrt(n);
}

const double kSamples[][3] = {
    {0.3, -0.2, 0.5}, {-1.1, 0.7, 0.9}, {0.05, 0.02, 0.1}, {2.0, -1.5, 0.4}, {0.4, 0.6, 2.5}};

TEST(Boussinesq, Equilibrium) {
  // div σ = 0: ∂σij/∂xj by central differences, relative to |σ|/h.
  for (const auto& p : kSamples) {
    const double h = 1e-5 * std::sqrt(p[0] * p[0] + p[1] * p[1] + p[2] * p[2]);
    const Stress3 s0 = boussinesq_stress(kP, kNu, p[0], p[1], p[2]);
    for (int i = 0; i < 3; ++i) {
      double div = 0;
      for (int j = 0; j < 3; ++j) {
        double q[3] = {p[0], p[1], p[2]};
        q[j] += h;
        const Stress3 sp = boussinesq_stress(kP, kNu, q[0], q[1], q[2]);
        q[j] -= 2 * h;
        const Stress3 sm = boussinesq_stress(kP, kNu, q[0], q[1], q[2]);
        div += (component(sp, i, j) - component(sm, i, j)) / (2 * h);
      }
      EXPECT_LT(std::abs(div) * h / norm(s0), 1e-8)
          << "row " << i << " at " << p[0] << "," << p[1] << "," << p[2];
    }
  }
}

TEST(Boussinesq, TractionFreeSurface) {
  // Away from the load the surface carries no traction: σzz = τxz = τyz = 0 at depth 0.
  for (double x : {-2.0, -0.3, 0.5, 1.7})
    for (double y : {-1.0, 0.0, 0.8}) {
      const Stress3 s = boussinesq_stress(kP, kNu, x, y, 0.0);
      EXPECT_NEAR(s.zz, 0, 1e-15);
      EXPECT_NEAR(s.xz, 0, 1e-15);
      EXPECT_NEAR(s.yz, 0, 1e-15);
      EXPECT_GT(std::abs(s.xx) + std::abs(s.yy), 1e-3);  // but not everything vanishes
    }
}

TEST(Boussinesq, VerticalForceBalance) {
  // ∫ σzz over a horizontal plane = −P: polar midpoint rule in r (substituted r = z·tan φ).
  const double z = 0.5;
  const int n = 4000;
  double sum = 0;
  for (int k = 0; k < n; ++k) {
    const double phi = (k + 0.5) * (std::numbers::pi / 2) / n;
    const double r = z * std::tan(phi),
                 dr = z / (std::cos(phi) * std::cos(phi)) * (std::numbers::pi / 2) / n;
    sum += boussinesq_stress(kP, kNu, r, 0, z).zz * 2 * std::numbers::pi * r * dr;
  }
  EXPECT_NEAR(sum, -kP, 0.01 * kP);
  EXPECT_NEAR(sum, -kP, 1e-5 * kP);  // the quadrature is in fact far better than 1 %
}

TEST(Boussinesq, AgreesWithHookesLawOnTheDisplacement) {
  const double G = 2.5, lambda = 2 * G * kNu / (1 - 2 * kNu);
  for (const auto& p : kSamples) {
    const double h = 1e-5;
    double grad[3][3];  // ∂u_i/∂x_j
    for (int j = 0; j < 3; ++j) {
      double q[3] = {p[0], p[1], p[2]};
      q[j] += h;
      const Vec3 up = boussinesq_displacement(kP, kNu, G, q[0], q[1], q[2]);
      q[j] -= 2 * h;
      const Vec3 um = boussinesq_displacement(kP, kNu, G, q[0], q[1], q[2]);
      grad[0][j] = (up.x - um.x) / (2 * h);
      grad[1][j] = (up.y - um.y) / (2 * h);
      grad[2][j] = (up.z - um.z) / (2 * h);
    }
    const double trace = grad[0][0] + grad[1][1] + grad[2][2];
    const Stress3 s = boussinesq_stress(kP, kNu, p[0], p[1], p[2]);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        const double hooke = G * (grad[i][j] + grad[j][i]) + (i == j ? lambda * trace : 0.0);
        EXPECT_NEAR(hooke, component(s, i, j), 1e-6 * norm(s))
            << i << j << " at " << p[0] << "," << p[1] << "," << p[2];
      }
  }
}

TEST(CubeLoad, CompressionUnderAPushingLoad) {
  const CubeLoadCase c = one_point_load(1.0, 0.3);
  const Stress3 s = c.stress_at({0, 0, 0.5});  // depth 0.5 right below the load
  EXPECT_LT(s.zz, 0);
  EXPECT_NEAR(s.zz, -3.0 / (2 * std::numbers::pi * 0.25), 1e-12);
  // World z points up, the half-space depth down: τxz flips sign against the half-space frame.
  const Stress3 off = c.stress_at({0.3, 0, 0.5});
  EXPECT_NEAR(off.xz, -boussinesq_stress(1.0, 0.3, 0.3, 0, 0.5).xz, 1e-15);
}

TEST(CubeLoad, TwoPointLoadSymmetry) {
  // +P at (−d, 0), −P at (+d, 0): mirroring x flips the sign of the normal stresses and of τyz
  // and keeps τxy, τxz; mirroring y keeps the normal stresses and τxz, flips τxy and τyz.
  const CubeLoadCase c = two_point_load(1.0, 0.3, 0.5);
  for (const auto& p : kSamples) {
    const Vec3 q{p[0] * 0.4, p[1] * 0.4, 1.0 - p[2] * 0.3};
    const Stress3 s = c.stress_at(q), mx = c.stress_at({-q.x, q.y, q.z}),
                  my = c.stress_at({q.x, -q.y, q.z});
    const double tol = 1e-13 * norm(s);
    EXPECT_NEAR(mx.xx, -s.xx, tol);
    EXPECT_NEAR(mx.yy, -s.yy, tol);
    EXPECT_NEAR(mx.zz, -s.zz, tol);
    EXPECT_NEAR(mx.xy, s.xy, tol);
    EXPECT_NEAR(mx.xz, s.xz, tol);
    EXPECT_NEAR(mx.yz, -s.yz, tol);
    EXPECT_NEAR(my.xx, s.xx, tol);
    EXPECT_NEAR(my.zz, s.zz, tol);
    EXPECT_NEAR(my.xy, -s.xy, tol);
    EXPECT_NEAR(my.xz, s.xz, tol);
    EXPECT_NEAR(my.yz, -s.yz, tol);
  }
}

TEST(CubeLoad, ImpossibleParametersAreRefused) {
  CubeLoadCase c = one_point_load();
  c.poisson = 0.5;
  EXPECT_THROW(c.validate(), InputError);
  c = one_point_load();
  c.loads[0].x = 1.5;
  EXPECT_THROW(c.validate(), InputError);
  c = one_point_load();
  c.loads.clear();
  EXPECT_THROW(c.validate(), InputError);
  c = one_point_load();
  c.min_depth = 0;
  EXPECT_THROW(c.validate(), InputError);
}

TEST(PlaneCut, AxisShortcutsAndProjection) {
  const PlaneCut z = parse_axis_plane("z=0.5", 1.0);
  EXPECT_EQ(z.frame.to_world({0.2, -0.3}).z, 0.5);
  const PlaneCut y = parse_axis_plane("y=-0.25", 1.0);
  const Vec3 w = y.frame.to_world({0.2, 0.7});
  EXPECT_DOUBLE_EQ(w.x, 0.2);
  EXPECT_DOUBLE_EQ(w.y, -0.25);
  EXPECT_DOUBLE_EQ(w.z, 0.7);
  // Eᵀ σ E: for the y cut, the 2D tensor is [[σxx, τxz], [τxz, σzz]].
  const Stress3 s{1, 2, 3, 4, 5, 6};
  const SymTensor2 t = in_plane_part(s, y.frame);
  EXPECT_EQ(t.xx, 1);
  EXPECT_EQ(t.xy, 5);
  EXPECT_EQ(t.yy, 3);
  // A general rectangle: a rotated frame preserves the in-plane eigenvalues of a tensor whose
  // plane part is isotropic-free.
  const PlaneCut r = make_plane_cut({0, 0, 0}, {1, 1, 0}, {0, 0, 1});
  const SymTensor2 tr = in_plane_part({2, 2, 5, 0, 0, 0}, r.frame);
  EXPECT_NEAR(tr.xx, 2, 1e-15);
  EXPECT_NEAR(tr.yy, 5, 1e-15);
  EXPECT_THROW(parse_axis_plane("z=1.5", 1.0), InputError);
  EXPECT_THROW(parse_axis_plane("w=0", 1.0), InputError);
  EXPECT_THROW(parse_axis_plane("z=abc", 1.0), InputError);
  EXPECT_THROW(make_plane_cut({0, 0, 0}, {1, 0, 0}, {1, 1, 0}), InputError);
}

TEST(PlaneCut, SampledFieldMatchesTheClosedForm) {
  const CubeLoadCase c = two_point_load();
  const PlaneCut cut = parse_axis_plane("y=0", 1.0);
  const TensorField2 f = sample_plane_cut(c, cut, 33, 17);
  ASSERT_EQ(f.mesh.points.size(), 33u * 17u);
  ASSERT_EQ(f.mesh.triangles.size(), 32u * 16u * 2u);
  // The oracle, written out here from the closed form (Timoshenko & Goodier §138, as in
  // boussinesq.h) rather than through the code's stress_at and in_plane_part: on the cut y = 0
  // the 2D point (x, z) is world (x, 0, z), its depth below the top face is 1 − z (clamped at
  // 1e-3), the loads superpose, and the 2D tensor is [[σxx, τxz], [τxz, σzz]] with τxz's sign
  // flipped because depth grows downwards.
  const double nu = c.poisson;
  for (std::size_t i = 0; i < f.mesh.points.size(); i += 37) {
    const Vec2 q = f.mesh.points[i];
    double sxx = 0, szz = 0, sxz = 0;
    for (const PointLoad& load : c.loads) {
      const double P = load.magnitude, x = q.x - load.x, y = -load.y;
      const double z = std::max(1.0 - q.y, 1e-3), rho = std::sqrt(x * x + y * y + z * z);
      const double k = P / (2 * std::numbers::pi * rho * rho);
      sxx += -k * (3 * z * x * x / std::pow(rho, 3) -
                   (1 - 2 * nu) * (z / rho - rho / (rho + z) +
                                   x * x * (2 * rho + z) / (rho * std::pow(rho + z, 2))));
      szz += -3 * P * std::pow(z, 3) / (2 * std::numbers::pi * std::pow(rho, 5));
      sxz += 3 * P * x * z * z / (2 * std::numbers::pi * std::pow(rho, 5));  // sign flipped
    }
    const double scale = std::abs(sxx) + std::abs(szz) + std::abs(sxz) + 1e-300;
    EXPECT_NEAR(f.tensors[i].xx, sxx, 1e-12 * scale) << i;
    EXPECT_NEAR(f.tensors[i].xy, sxz, 1e-12 * scale) << i;
    EXPECT_NEAR(f.tensors[i].yy, szz, 1e-12 * scale) << i;
  }
  // The top edge touches the load points: the depth clamp keeps everything finite.
  for (const SymTensor2& t : f.tensors)
    ASSERT_TRUE(std::isfinite(t.xx) && std::isfinite(t.xy) && std::isfinite(t.yy));
  EXPECT_THROW(sample_plane_cut(c, cut, 1, 10), InputError);
  EXPECT_THROW(sample_plane_cut(c, make_plane_cut({0, 0, 0}, {2, 0, 0}, {0, 1, 0}), 4, 4),
               InputError);
}

}  // namespace
}  // namespace tl
