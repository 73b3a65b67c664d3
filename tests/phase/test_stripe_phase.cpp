// The global stripe phase against fields whose answer is known: a constant direction gives
// straight parallel stripes of exactly the target period; concentric major trajectories give
// circular stripes; an isolated wedge and an isolated trisector give one branch triangle at the
// point and a pattern continuous everywhere else.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>

#include "common/grid_field.h"
#include "core/check.h"
#include "core/error.h"
#include "field/eigen2.h"
#include "field/invariants.h"
#include "field/mesh_metrics.h"
#include "phase/phase_alignment.h"
#include "phase/phase_setup.h"
#include "phase/stripe_phase.h"
#include "phase/stripe_phase_io.h"
#include "phase/subdivided_mesh.h"
#include "sources/plane_cut.h"

namespace tl {
namespace {

// The gradient of the phase in triangle t (constant: the phase is linear there).
Vec2 gradient(const TensorField2& f, const StripePhase& s, std::size_t t) {
  const auto& tri = f.mesh.triangles[t];
  const Vec2 e1 = f.mesh.points[tri[1]] - f.mesh.points[tri[0]];
  const Vec2 e2 = f.mesh.points[tri[2]] - f.mesh.points[tri[0]];
  const double d1 = s.corner_phase[t][1] - s.corner_phase[t][0];
  const double d2 = s.corner_phase[t][2] - s.corner_phase[t][0];
  const double det = cross(e1, e2);
  return {(d1 * e2.y - d2 * e1.y) / det, (d2 * e1.x - d1 * e2.x) / det};
}

// Calls visit(u, t, a, b) once for every edge ab shared by two triangles u < t of the mesh.
template <typename Visit>
void for_each_shared_edge(const TriMesh2& mesh, Visit visit) {
  std::map<std::pair<uint32_t, uint32_t>, uint32_t> first;  // edge → the first triangle seen
  for (uint32_t t = 0; t < mesh.triangles.size(); ++t)
    for (int c = 0; c < 3; ++c) {
      const uint32_t a = mesh.triangles[t][c], b = mesh.triangles[t][(c + 1) % 3];
      const auto [it, fresh] = first.emplace(std::make_pair(std::min(a, b), std::max(a, b)), t);
      if (!fresh) visit(it->second, t, a, b);
    }
}

// The largest jump of cos(phase) — an even stripe profile — at the two ends of every edge
// shared by two triangles that are not branch or fork triangles.
double worst_seam(const TensorField2& f, const StripePhase& s) {
  double worst = 0;
  for_each_shared_edge(f.mesh, [&](uint32_t u, uint32_t t, uint32_t a, uint32_t b) {
    if (s.kind[u] != PhaseTriangle::kRegular || s.kind[t] != PhaseTriangle::kRegular) return;
    for (uint32_t v : {a, b}) {
      double pu = 0, pt = 0;
      for (int k = 0; k < 3; ++k) {
        if (f.mesh.triangles[u][k] == v) pu = s.corner_phase[u][k];
        if (f.mesh.triangles[t][k] == v) pt = s.corner_phase[t][k];
      }
      worst = std::max(worst, std::abs(std::cos(pu) - std::cos(pt)));
    }
  });
  return worst;
}

void expect_straight_stripes(std::size_t direct_below) {
  // Major eigenvector at 0.4 rad everywhere: the phase grows along the minor one, n = (−sin, cos).
  const double angle = 0.4, c = std::cos(angle), s = std::sin(angle);
  const TensorField2 f = testing::grid_field(41, {0, 0}, {1, 1}, [&](Vec2) {
    // R·diag(2, 1)·Rᵀ
    return SymTensor2{2 * c * c + s * s, c * s, 2 * s * s + c * c};
  });
  StripePhaseParams params{EigenField::kMajor, 0.1};
  params.direct_below = direct_below;
  const StripePhase phase = solve_stripe_phase(f, params);
  const double nu = 2 * std::numbers::pi / 0.1;
  EXPECT_NEAR(phase.frequency, nu, 1e-12);
  EXPECT_LT(phase.eigenvalue, 1e-6 * nu * nu);
  for (std::size_t t = 0; t < f.mesh.triangles.size(); ++t) {
    ASSERT_EQ(phase.kind[t], PhaseTriangle::kRegular) << t;
    const Vec2 g = gradient(f, phase, t);
    // ±ν·n: stripes along the major direction, exactly the target period.
    EXPECT_NEAR(std::abs(dot(g, Vec2{-s, c})), nu, 1e-6 * nu) << t;
    EXPECT_NEAR(dot(g, Vec2{c, s}), 0, 1e-6 * nu) << t;
  }
  EXPECT_LT(worst_seam(f, phase), 1e-9);
}

TEST(StripePhase, ConstantDirectionGivesStraightStripesOfTheTargetPeriod) {
  expect_straight_stripes(1u << 20);  // solved directly
}

// The multilevel path (aggregates, coarse solve, smoothing back up) represents a wave of the
// target frequency exactly, so it gives the same straight stripes.
TEST(StripePhase, MultilevelGivesTheSameStraightStripes) {
  expect_straight_stripes(100);
}

void expect_circular_stripes(std::size_t direct_below) {
  // T = t tᵀ·r² + 0.01·I with t the tangent: major trajectories are circles about the origin,
  // the minor eigenvector is radial, so the phase grows with r.
  const TensorField2 f = testing::grid_field(81, {-1, -1}, {1, 1}, [](Vec2 p) {
    return SymTensor2{p.y * p.y + 0.01, -p.x * p.y, p.x * p.x + 0.01};
  });
  StripePhaseParams params{EigenField::kMajor, 0.1};
  params.direct_below = direct_below;
  const StripePhase phase = solve_stripe_phase(f, params);
  const double nu = phase.frequency;
  int checked = 0;
  double worst_angle = 0, worst_rate = 0;
  for (std::size_t t = 0; t < f.mesh.triangles.size(); ++t) {
    const auto& tri = f.mesh.triangles[t];
    const Vec2 centre =
        (1.0 / 3) * (f.mesh.points[tri[0]] + f.mesh.points[tri[1]] + f.mesh.points[tri[2]]);
    const double r = length(centre);
    if (r < 0.4 || r > 0.9 || phase.kind[t] != PhaseTriangle::kRegular) continue;
    const Vec2 g = gradient(f, phase, t);
    const double cosine = std::abs(dot(g, (1 / r) * centre)) / length(g);
    worst_angle = std::max(worst_angle, std::acos(std::min(1.0, cosine)) * 180 / std::numbers::pi);
    worst_rate = std::max(worst_rate, std::abs(length(g) / nu - 1));
    ++checked;
  }
  ASSERT_GT(checked, 3000);
  std::printf("circles: %d triangles, worst angle %.3f deg, worst |∇φ|/ν − 1 = %.4f\n", checked,
              worst_angle, worst_rate);
  // Measured on this 81² grid: 0.75° and 2.2 % (the discrete minimiser's amplitude varies with
  // r, and the square's boundary is free), against 0 for the exact φ = ν·r.
  EXPECT_LT(worst_angle, 1.5);
  EXPECT_LT(worst_rate, 0.03);
  EXPECT_LT(worst_seam(f, phase), 1e-9);
}

TEST(StripePhase, ConcentricTrajectoriesGiveCircularStripes) {
  expect_circular_stripes(1u << 20);  // directly
}

TEST(StripePhase, MultilevelGivesTheSameCircularStripes) {
  expect_circular_stripes(500);
}

// α = a·x' + b·y', β = c·x' + d·y' about an off-grid point (so it lies inside one triangle).
void expect_one_branch_triangle_at(double a, double b, double c, double d) {
  const Vec2 p0{0.013, -0.007};
  const TensorField2 f = testing::grid_field(41, {-1, -1}, {1, 1}, [&](Vec2 p) {
    const double x = p.x - p0.x, y = p.y - p0.y;
    const double alpha = a * x + b * y, beta = c * x + d * y;
    return SymTensor2{3 + alpha, beta, 3 - alpha};
  });
  for (EigenField which : {EigenField::kMajor, EigenField::kMinor}) {
    const StripePhase phase = solve_stripe_phase(f, {which, 0.15});
    int branches = 0;
    for (std::size_t t = 0; t < f.mesh.triangles.size(); ++t) {
      if (phase.kind[t] != PhaseTriangle::kBranch) continue;
      ++branches;
      const auto& tri = f.mesh.triangles[t];
      const Vec2 q[3] = {f.mesh.points[tri[0]], f.mesh.points[tri[1]], f.mesh.points[tri[2]]};
      const bool inside = cross(q[1] - q[0], p0 - q[0]) >= 0 &&
                          cross(q[2] - q[1], p0 - q[1]) >= 0 && cross(q[0] - q[2], p0 - q[2]) >= 0;
      EXPECT_TRUE(inside) << "branch triangle " << t << " does not hold the degenerate point";
    }
    EXPECT_EQ(branches, 1);
    // Around the point, and everywhere else, the stripes are continuous.
    EXPECT_LT(worst_seam(f, phase), 1e-9);
  }
}

TEST(StripePhase, IsolatedWedgeIsOneBranchTriangle) {
  expect_one_branch_triangle_at(1, 0, 0, 1);  // α = x, β = y: δ = 1 > 0
}

TEST(StripePhase, IsolatedTrisectorIsOneBranchTriangle) {
  expect_one_branch_triangle_at(1, 0, 0, -1);  // α = x, β = −y: δ = −1 < 0
}

// Eq. 5 through the solve: a constant direction (major along x) whose minor eigenvalue rises
// across the stripes; with the frequency scaled per vertex by F(λ2) the stripes' spacing
// follows 1/F exactly (the target is integrable: F depends on y only), with no fork.
TEST(StripePhase, FrequencyScaleSetsTheSpacing) {
  const auto lambda2 = [](double y) { return -1.5 + 3 * y; };
  const TensorField2 f = testing::grid_field(61, {0, 0}, {1, 1}, [&](Vec2 p) {
    return SymTensor2{2, 0, lambda2(p.y)};
  });
  const EigenvalueMapping F{1, 0.5};
  StripePhaseParams params{EigenField::kMajor, 0.1};
  for (const SymTensor2& t : f.tensors) params.frequency_scale.push_back(F(t.yy));
  const StripePhase phase = solve_stripe_phase(f, params);
  EXPECT_TRUE(phase.frequency_scaled);
  double worst = 0;
  for (std::size_t t = 0; t < f.mesh.triangles.size(); ++t) {
    ASSERT_EQ(phase.kind[t], PhaseTriangle::kRegular) << t;
    const auto& tri = f.mesh.triangles[t];
    const Vec2 centre =
        (1.0 / 3) * (f.mesh.points[tri[0]] + f.mesh.points[tri[1]] + f.mesh.points[tri[2]]);
    const Vec2 g =
        sample_phase(phase, f.mesh, static_cast<uint32_t>(t), {1.0 / 3, 1.0 / 3, 1.0 / 3}).gradient;
    // The phase is linear per triangle while F is not: compare with F's mean over the triangle
    // (its value at the centroid, to second order).
    worst = std::max(worst, std::abs(std::abs(g.y) / (phase.frequency * F(lambda2(centre.y))) - 1));
    EXPECT_LT(std::abs(g.x), 1e-6 * phase.frequency) << t;
  }
  std::printf("Eq. 5 in the solve: worst |dphi/dy| / (nu F) - 1 = %.2e\n", worst);
  // Measured 4.6e-3 (ω averages F of an edge's two ends: second order in the edge length);
  // without the scale the spacing would be off by up to 83 % (1/F − 1 at λ2 = −1.5).
  EXPECT_LT(worst, 1e-2);
  // Refused as broken invariants (the pipeline builds the scales): one per vertex or none,
  // positive and finite.
  params.frequency_scale.pop_back();
  EXPECT_THROW(solve_stripe_phase(f, params), InternalError);
  params.frequency_scale.push_back(0.0);
  EXPECT_THROW(solve_stripe_phase(f, params), InternalError);
}

// θ of a fork triangle: the corners' values, linear along each side, one whole turn around.
TEST(StripePhase, ForkAngleTurnsOnceAroundTheCentroid) {
  const double third = 2 * std::numbers::pi / 3;
  // At corner 0 the jump ends: 0 or 2π.
  EXPECT_NEAR(std::remainder(fork_angle({1, 0, 0}), 2 * std::numbers::pi), 0, 1e-12);
  EXPECT_NEAR(fork_angle({0, 1, 0}), third, 1e-12);
  EXPECT_NEAR(fork_angle({0, 0, 1}), 2 * third, 1e-12);
  for (double u : {0.1, 0.5, 0.9}) {
    EXPECT_NEAR(fork_angle({1 - u, u, 0}), u * third, 1e-12);        // side 0 → 1
    EXPECT_NEAR(fork_angle({0, 1 - u, u}), (1 + u) * third, 1e-12);  // side 1 → 2
    EXPECT_NEAR(fork_angle({u, 0, 1 - u}), (2 + u) * third, 1e-12);  // side 2 → 0 (to 2π)
  }
  // Constant along a ray from the centroid.
  const std::array<double, 3> side{0.6, 0.4, 0}, centre{1.0 / 3, 1.0 / 3, 1.0 / 3};
  const std::array<double, 3> half{0.5 * (side[0] + centre[0]), 0.5 * (side[1] + centre[1]),
                                   0.5 * (side[2] + centre[2])};
  EXPECT_NEAR(fork_angle(half), fork_angle(side), 1e-12);
}

// The phase of the two triangles beside every edge of the two-point load's mesh, compared at
// five points along the edge (so hanging nodes and cell sides, which lie on or across these
// edges, are covered wherever they fall): outside branch triangles the two agree up to a sign
// and whole periods to 1e-6 periods (the stripe pattern is the same), and exactly — no jump at
// all — except along the cuts from forks and degenerate points, which are few edges.
TEST(StripePhase, BothSidesOfEveryEdgeAgree) {
  const CubeLoadCase loads = two_point_load();
  const TensorField2 f =
      sample_plane_cut(loads, parse_axis_plane("z=0.5", loads.half_size), 65, 65);
  const StripePhase phase = solve_stripe_phase(f, {EigenField::kMajor, 0.15});
  double worst = 0;
  int edges = 0, jumps = 0, forks = 0;
  const auto bary_of = [&](uint32_t t, uint32_t vertex, double w, uint32_t other) {
    std::array<double, 3> b{0, 0, 0};
    for (int k = 0; k < 3; ++k) {
      if (f.mesh.triangles[t][k] == vertex) b[k] = w;
      if (f.mesh.triangles[t][k] == other) b[k] = 1 - w;
    }
    return b;
  };
  for (PhaseTriangle k : phase.kind)
    forks += k == PhaseTriangle::kForkPositive || k == PhaseTriangle::kForkNegative;
  for_each_shared_edge(f.mesh, [&](uint32_t u, uint32_t t, uint32_t a, uint32_t b) {
    if (phase.kind[u] == PhaseTriangle::kBranch || phase.kind[t] == PhaseTriangle::kBranch) return;
    ++edges;
    bool jumped = false;
    for (double w : {0.0, 0.25, 0.5, 0.75, 1.0}) {
      const double pu =
          sample_phase(phase, f.mesh, u, bary_of(u, a, w, b)).phase / (2 * std::numbers::pi);
      const double pt =
          sample_phase(phase, f.mesh, t, bary_of(t, a, w, b)).phase / (2 * std::numbers::pi);
      // Up to whole periods and a sign.
      const double same = std::abs(pu - pt - std::round(pu - pt));
      const double flipped = std::abs(pu + pt - std::round(pu + pt));
      worst = std::max(worst, std::min(same, flipped));
      jumped |= std::abs(pu - pt) > 1e-9;
    }
    jumps += jumped;
  });
  std::printf("%d edges, %d with a jump (cuts), %d fork triangles, worst %.2e periods\n", edges,
              jumps, forks, worst);
  EXPECT_GT(edges, 10000);
  EXPECT_LT(worst, 1e-6);
  EXPECT_GT(forks, 0);  // the two-point load at this period has forks
  // Cuts are lines, not areas: measured 932 of 12145 edges (7.7 %) for 25 forks and the
  // degenerate points, each cut running from its point along the orientation tree.
  EXPECT_LT(jumps, edges / 10);
}

// The renderer's form of the phase sample (a sub-triangle and the field triangle's weight
// gradients, no corners): the same phase, bit for bit, and the same gradient to rounding, in
// regular, fork and branch triangles, on the field's own triangles and cut two and three times.
TEST(StripePhase, SampleFromWeightGradientsIsTheCornersSample) {
  const CubeLoadCase loads = two_point_load();
  const TensorField2 f =
      sample_plane_cut(loads, parse_axis_plane("z=0.5", loads.half_size), 33, 33);
  for (int k : {1, 2, 3}) {
    StripePhaseParams params{EigenField::kMajor, 0.15};
    params.subdivision = k;
    const StripePhase phase = solve_stripe_phase(f, params);
    std::map<PhaseTriangle, int> kinds;
    double worst = 0;
    for (uint32_t t = 0; t < f.mesh.triangles.size(); ++t) {
      const auto& tri = f.mesh.triangles[t];
      const Vec2 a = f.mesh.points[tri[0]], e1 = f.mesh.points[tri[1]] - a,
                 e2 = f.mesh.points[tri[2]] - a;
      const double det = cross(e1, e2);
      const Vec2 grad_w1{e2.y / det, -e2.x / det}, grad_w2{-e1.y / det, e1.x / det};
      for (int i = 1; i < 12; ++i)
        for (int j = 1; i + j < 12; ++j) {  // a lattice of points inside, sub-triangle sides too
          const std::array<double, 3> bary{1 - (i + j) / 12.0, i / 12.0, j / 12.0};
          const PhaseSample want = sample_phase(phase, f.mesh, t, bary);
          const SolvedPoint at = locate_solved_point(k, t, bary);
          ++kinds[phase.kind[at.triangle]];
          const PhaseSample got = sample_phase(phase, at, grad_w1, grad_w2);
          ASSERT_EQ(got.phase, want.phase) << "k " << k << " triangle " << t;
          const double scale = std::max(1.0, std::hypot(want.gradient.x, want.gradient.y));
          worst = std::max(worst, std::hypot(got.gradient.x - want.gradient.x,
                                             got.gradient.y - want.gradient.y) /
                                      scale);
        }
    }
    EXPECT_LT(worst, 1e-11) << "k " << k;
    EXPECT_GT(kinds[PhaseTriangle::kRegular], 1000);
    EXPECT_GT(kinds[PhaseTriangle::kBranch], 0) << "k " << k;  // the field's degenerate points
    EXPECT_GT(kinds[PhaseTriangle::kForkPositive] + kinds[PhaseTriangle::kForkNegative], 0)
        << "k " << k;
  }
}

// The alignment measure on a field whose answer is known: concentric major trajectories, the
// phase's iso-lines circles, so nearly every point is within 10° (and the measure sees a
// deliberately rotated phase as off).
TEST(StripePhase, AlignmentMeasureOnConcentricCircles) {
  const TensorField2 f = testing::grid_field(81, {-1, -1}, {1, 1}, [](Vec2 p) {
    return SymTensor2{p.y * p.y + 0.01, -p.x * p.y, p.x * p.x + 0.01};
  });
  const StripePhase phase = solve_stripe_phase(f, {EigenField::kMajor, 0.1});
  const AlignmentStats a = measure_phase_alignment(f, phase, 200);
  EXPECT_GT(a.samples, 30000u);
  EXPECT_GT(a.within_10deg, 0.99);
  EXPECT_LT(a.median_deg, 1.0);
  // The minor field's phase measured against the major field's stripes: 90° off everywhere.
  StripePhase wrong = solve_stripe_phase(f, {EigenField::kMinor, 0.1});
  wrong.field = EigenField::kMajor;
  EXPECT_LT(measure_phase_alignment(f, wrong, 200).within_10deg, 0.05);
}

// The parameters are the pipeline's, not the user's: a value out of range is an InternalError
// that names the invariant, not an InputError with advice.
TEST(StripePhase, ImpossibleParametersAreRefused) {
  const TensorField2 f = testing::grid_field(3, {0, 0}, {1, 1}, [](Vec2) {
    return SymTensor2{2, 0, 1};
  });
  EXPECT_THROW(solve_stripe_phase(f, {EigenField::kMajor, 0.0}), InternalError);
  EXPECT_THROW(solve_stripe_phase(f, {EigenField::kMajor, -1.0}), InternalError);
  EXPECT_THROW(solve_stripe_phase(f, {EigenField::kMajor, 0.1, 0}), InternalError);
  try {
    solve_stripe_phase(f, {EigenField::kMajor, -1.0});
  } catch (const InternalError& e) {
    EXPECT_NE(std::string(e.what()).find("the stripe period is a positive length"),
              std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("stripe_phase.cpp:"), std::string::npos) << e.what();
  }
}

// The cache gives back every field of the phase, and refuses payloads that disagree in count or
// carry an unknown triangle kind; the key follows every parameter.
TEST(StripePhaseCache, RoundTripAndRefusals) {
  const TensorField2 f = testing::grid_field(21, {-1, -1}, {1, 1}, [](Vec2 p) {
    return SymTensor2{3 + p.x, p.y, 3 - p.x};  // a wedge at the origin: a branch triangle
  });
  const StripePhase s = solve_stripe_phase(f, {EigenField::kMajor, 0.2});
  std::string why;
  const auto back = decode_stripe_phase(encode_stripe_phase(s), why);
  ASSERT_TRUE(back) << why;
  EXPECT_EQ(back->field, s.field);
  EXPECT_EQ(back->frequency, s.frequency);
  EXPECT_EQ(back->eigenvalue, s.eigenvalue);
  EXPECT_EQ(back->corner_phase, s.corner_phase);
  EXPECT_EQ(back->kind, s.kind);
  ASSERT_EQ(s.branches.size(), 1u);
  EXPECT_EQ(*back, s);
  StripePhase bad = s;
  bad.branches.clear();  // a branch triangle whose phases are missing
  EXPECT_FALSE(decode_stripe_phase(encode_stripe_phase(bad), why));
  EXPECT_NE(why.find("without its phases"), std::string::npos) << why;
  bad = s;
  bad.kind.pop_back();
  EXPECT_FALSE(decode_stripe_phase(encode_stripe_phase(bad), why));
  EXPECT_NE(why.find("disagree"), std::string::npos) << why;
  bad = s;
  bad.kind[0] = static_cast<PhaseTriangle>(7);
  EXPECT_FALSE(decode_stripe_phase(encode_stripe_phase(bad), why));
  EXPECT_NE(why.find("bad enumerator"), std::string::npos) << why;
  const std::string k = stripe_phase_cache_key("0123", {EigenField::kMajor, 0.2});
  EXPECT_NE(k, stripe_phase_cache_key("0124", {EigenField::kMajor, 0.2}));
  EXPECT_NE(k, stripe_phase_cache_key("0123", {EigenField::kMinor, 0.2}));
  EXPECT_NE(k, stripe_phase_cache_key("0123", {EigenField::kMajor, 0.21}));
  EXPECT_EQ(k, stripe_phase_cache_key("0123", {EigenField::kMajor, 0.2}));
}

}  // namespace
}  // namespace tl

namespace tl {

// Eq. 5's hand-off (phase_setup.h) against the closed form: on a field with λ1 = 2 + y and
// λ2 = −1 + x (diagonal tensors), the major field's scale is F_ref/F(λ2), the minor's
// F_ref/F(λ1), F_ref the smallest F; without Eq. 5 the phase is even with F_ref 1; the period
// is raised to four mean edge lengths where the mesh cannot carry the one asked.
TEST(PhaseSetup, Eq5ScaleAndReferenceFollowTheMappedEigenvalues) {
  const TensorField2 f = testing::grid_field(9, {0, 0}, {1, 1}, [](Vec2 p) {
    return SymTensor2{2 + p.y, 0, -1 + p.x};
  });
  EigenvalueMapping mapping;
  mapping.a = 1, mapping.sigma = 0.8, mapping.lambda_ref = 2;
  const auto F = [&](double lambda) { return 1 + 0.8 * std::tanh(lambda / 2); };
  for (const EigenField which : {EigenField::kMajor, EigenField::kMinor}) {
    const PhaseSetup s = phase_setup(f, which, 1.0, mapping);
    const auto lambda = [&](Vec2 p) { return which == EigenField::kMajor ? -1 + p.x : 2 + p.y; };
    // One F_ref for both fields: the smallest F of either eigenvalue (here λ2 = −1 + x at x = 0).
    const double reference = F(-1);
    EXPECT_NEAR(s.frequency_reference, reference, 1e-15);
    ASSERT_EQ(s.params.frequency_scale.size(), f.mesh.points.size());
    for (std::size_t v = 0; v < f.mesh.points.size(); ++v)
      EXPECT_NEAR(s.params.frequency_scale[v], reference / F(lambda(f.mesh.points[v])), 1e-14) << v;
    EXPECT_EQ(s.params.field, which);
    EXPECT_EQ(s.params.period, 1.0);  // the mesh carries it (four mean edges: 0.56)
  }
  const PhaseSetup even = phase_setup(f, EigenField::kMajor, 1.0, std::nullopt);
  EXPECT_TRUE(even.params.frequency_scale.empty());
  EXPECT_EQ(even.frequency_reference, 1);
  // Too fine for the mesh: its triangles cut (as far as 64 segments an edge), and then, with
  // no vertices to spare, the period raised by whole octaves to four mean edges.
  const PhaseSetup cut = phase_setup(f, EigenField::kMajor, 0.1, std::nullopt);
  EXPECT_EQ(cut.params.subdivision, stripe_phase_subdivision(f.mesh, 0.1, kPhaseVertexBudget));
  EXPECT_GT(cut.params.subdivision, 1);
  EXPECT_EQ(cut.params.period, 0.1);
  EXPECT_FALSE(cut.raised());
  EXPECT_EQ(cut.period_asked, 0.1);
  EXPECT_EQ(cut.vertices_asked, subdivided_vertex_count(f.mesh, cut.params.subdivision));
  const PhaseSetup raised = phase_setup(f, EigenField::kMajor, 0.1, std::nullopt, 1);
  EXPECT_EQ(raised.params.subdivision, 1);
  EXPECT_EQ(raised.params.period, stripe_phase_period(f.mesh, 0.1));
  EXPECT_GT(raised.params.period, 0.4);
  // What the render says (film.phase_memory_mb): the period asked, and the vertices it needs.
  EXPECT_TRUE(raised.raised());
  EXPECT_EQ(raised.stripes_per_fork(), 8);  // 0.1 → 0.8, the first octave past the limit 0.56
  EXPECT_EQ(cut.stripes_per_fork(), 1);
  EXPECT_EQ(raised.period_asked, 0.1);
  EXPECT_EQ(raised.vertices_asked, cut.vertices_asked);
  // A budget of exactly the vertices asked carries the period; one fewer does not.
  EXPECT_FALSE(phase_setup(f, EigenField::kMajor, 0.1, std::nullopt, cut.vertices_asked).raised());
  EXPECT_TRUE(
      phase_setup(f, EigenField::kMajor, 0.1, std::nullopt, cut.vertices_asked - 1).raised());
}

// film.phase_memory_mb in vertices: the default 2800 MB is the default budget.
TEST(PhaseSetup, MemoryBudgetInVerticesAtSevenHundredBytesEach) {
  EXPECT_EQ(phase_vertex_budget(2800), kPhaseVertexBudget);
  EXPECT_EQ(phase_vertex_budget(14000), 20'000'000u);
  EXPECT_EQ(phase_vertex_budget(1e-9), 1u);
}

// The period solved for: four mean edges of the mesh solved on at least, a whole octave above
// the one asked (or that limit when it lies within 10 % of an octave), so that one level of it
// is exactly what a pattern draws.
TEST(StripePhase, PeriodIsRaisedByWholeOctaves) {
  const TensorField2 f = testing::grid_field(9, {0, 0}, {1, 1}, [](Vec2) {
    return SymTensor2{2, 0, 1};
  });
  const double limit = 4 * mean_edge_length(f.mesh);
  EXPECT_EQ(stripe_phase_period(f.mesh, 2 * limit), 2 * limit);  // carried as asked
  EXPECT_EQ(stripe_phase_period(f.mesh, limit / 3), 4 * (limit / 3));
  EXPECT_EQ(stripe_phase_period(f.mesh, limit / 1.05), limit);      // within 10 %: the limit
  EXPECT_EQ(stripe_phase_period(f.mesh, limit / 3, 3), limit / 3);  // cut 3 times: carried
  // The cut that brings four edges within 10 % of the period, and no more.
  EXPECT_EQ(stripe_phase_subdivision(f.mesh, limit / 3, 1u << 30), 3);
  EXPECT_EQ(stripe_phase_subdivision(f.mesh, limit / 3.2, 1u << 30), 3);
  EXPECT_EQ(stripe_phase_subdivision(f.mesh, limit / 3.4, 1u << 30), 4);
  EXPECT_EQ(stripe_phase_subdivision(f.mesh, 2 * limit, 1u << 30), 1);
  // Within a vertex budget: 81 vertices, 208 edges, 128 triangles; cut k times,
  // 81 + 208 (k − 1) + 128 (k − 1)(k − 2)/2 (k = 3: 625, k = 4: 1089).
  EXPECT_EQ(subdivided_vertex_count(f.mesh, 3), 625u);
  EXPECT_EQ(subdivided_vertex_count(f.mesh, 4), 1089u);
  EXPECT_EQ(stripe_phase_subdivision(f.mesh, limit / 3.4, 1088), 3);
  EXPECT_EQ(stripe_phase_subdivision(f.mesh, limit / 3.4, 1089), 4);
}

}  // namespace tl
