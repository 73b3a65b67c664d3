// The vector path of the shading (shading_batch.h, the layers' batch kernels) against the scalar
// code it stands for: every lane of every random batch must give the scalar bits — the analysis
// (eigen_decompose_fast, compute_invariants, pattern_frequency), each layer kind alone and in
// stacks with both blend modes, degenerate cells, missing phases, infinite and vanishing η —
// and the exact floor it needs must be std::floor bit for bit.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "common/layers.h"
#include "shading/lanes.h"
#include "shading/layer.h"
#include "shading/shading_batch.h"

namespace tl {
namespace {

using testing::as;

uint64_t bits(double x) {
  return std::bit_cast<uint64_t>(x);
}

// Doubles of every size, signs, zeros, exact halves and integers, the 2^52 boundary.
double awkward(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1, 1);
  std::uniform_int_distribution<int> pick(0, 9), exponent(-60, 60);
  switch (pick(rng)) {
    case 0:
      return std::ldexp(u(rng), exponent(rng));
    case 1:
      return std::round(u(rng) * 40) / 2;  // halves and integers
    case 2:
      return pick(rng) < 5 ? 0.0 : -0.0;
    case 3:
      return std::copysign(0x1p52 + std::round(u(rng) * 8), u(rng));
    case 4:
      return std::nextafter(std::round(u(rng) * 10), u(rng) * 20);
    default:
      return u(rng) * 1000;
  }
}

TEST(Lanes, FloorIsStdFloorBitForBit) {
  std::mt19937_64 rng(11);
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int round = 0; round < 4000; ++round) {
    LaneDoubles x;
    for (double& v : x) v = awkward(rng);
    if (round == 0)
      x = {inf,  -inf,   nan,     -0.0,       0.0,           0.5,          -0.5,  1.5,
           -1.5, 0x1p52, -0x1p52, 0x1p53 + 2, -0x1p52 + 0.5, 0x1p52 - 0.5, 1e308, -1e-300};
    LaneDoubles out;
    store(floor_of(load(x)), out);
    for (std::size_t i = 0; i < kBatchLanes; ++i) {
      if (std::isnan(x[i])) {
        EXPECT_TRUE(std::isnan(out[i]));
        continue;
      }
      ASSERT_EQ(bits(out[i]), bits(std::floor(x[i]))) << x[i];
    }
  }
}

// A batch of random samples: tensors isotropic, zero, of either sign and every size;
// derivatives zero, tiny, ordinary and overflowing (η = ∞); phases present or not.
ShadingBatch random_batch(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0, 1), c(-1, 1);
  std::uniform_int_distribution<int> count(1, kBatchLanes), pick(0, 7), cls(0, 3);
  ShadingBatch b;
  b.count = count(rng);
  b.footprint = std::ldexp(1.0, -pick(rng) % 4);
  const auto derivative = [&] {
    switch (pick(rng)) {
      case 0:
        return 0.0;
      case 1:
        return 1e-12 * c(rng);
      case 2:
        return 1e200 * c(rng);
      default:
        return 0.05 * c(rng);
    }
  };
  for (std::size_t i = 0; i < static_cast<std::size_t>(b.count); ++i) {
    b.x[i] = c(rng), b.y[i] = c(rng);
    b.cell[i] = static_cast<uint32_t>(pick(rng));
    b.cls[i] = static_cast<CellClass>(cls(rng));
    b.parameterization[i] = pick(rng) < 6 ? Parameterization::kQuad : Parameterization::kFallback;
    b.s[i] = pick(rng) == 0 ? std::round(u(rng) * 4) / 4 : u(rng);
    b.t[i] = pick(rng) == 0 ? std::round(u(rng) * 4) / 4 : u(rng);
    const double size = std::ldexp(1.0, static_cast<int>(c(rng) * 12));
    b.txx[i] = size * c(rng), b.txy[i] = size * c(rng), b.tyy[i] = size * c(rng);
    switch (pick(rng)) {
      case 0:
        b.tyy[i] = b.txx[i], b.txy[i] = 0;  // isotropic
        break;
      case 1:
        b.txx[i] = b.txy[i] = b.tyy[i] = 0;
        break;
      case 2:
        b.txy[i] = pick(rng) < 4 ? 0.0 : -0.0;  // on the half-angle formulas' branch cut
        break;
      default:
        break;
    }
    b.ds_dx[i] = derivative(), b.ds_dy[i] = derivative();
    b.dt_dx[i] = derivative(), b.dt_dy[i] = derivative();
    b.pixel_world[i] = 0.01 * u(rng);
    b.has_phase_minor[i] = pick(rng) < 6;
    b.has_phase_major[i] = pick(rng) < 6;
    b.reference_minor[i] = pick(rng) < 4 ? 0.0 : 1 + u(rng);
    b.reference_major[i] = pick(rng) < 4 ? 0.0 : 1 + u(rng);
    b.phase_minor[i] = 60 * c(rng), b.phase_major[i] = 60 * c(rng);
    b.pds_dx[i] = derivative(), b.pds_dy[i] = derivative();
    b.pdt_dx[i] = derivative(), b.pdt_dy[i] = derivative();
  }
  return b;
}

void expect_same_vec(Vec2 a, Vec2 b, const std::string& what) {
  EXPECT_EQ(bits(a.x), bits(b.x)) << what;
  EXPECT_EQ(bits(a.y), bits(b.y)) << what;
}

TEST(ShadingBatch, AnalysisGivesEachLaneTheScalarBits) {
  std::mt19937_64 rng(3);
  const double A = 0.0123;
  int isotropic = 0;
  for (int round = 0; round < 2000; ++round) {
    ShadingBatch b = random_batch(rng);
    pad_and_analyse(b, A);
    for (int i = 0; i < b.count; ++i) {
      const ShadingPoint p = point_at(b, i);
      const Eigen2 e = eigen_decompose_fast(p.tensor);
      EXPECT_EQ(bits(p.eigen.lambda1), bits(e.lambda1));
      EXPECT_EQ(bits(p.eigen.lambda2), bits(e.lambda2));
      expect_same_vec(p.eigen.major, e.major, "major");
      expect_same_vec(p.eigen.minor, e.minor, "minor");
      EXPECT_EQ(p.eigen.isotropic, e.isotropic);
      isotropic += e.isotropic;
      const Invariants inv = compute_invariants(e, A);
      EXPECT_EQ(bits(p.invariants.tau), bits(inv.tau));
      EXPECT_EQ(bits(p.invariants.tau_r), bits(inv.tau_r));
      EXPECT_EQ(bits(p.invariants.det), bits(inv.det));
      EXPECT_EQ(bits(p.invariants.trace), bits(inv.trace));
      const Eta cell = pattern_frequency(p.per_pixel), phase = pattern_frequency(p.phase_per_pixel);
      const auto k = static_cast<std::size_t>(i);
      EXPECT_EQ(bits(b.eta_s[k]), bits(cell.s));
      EXPECT_EQ(bits(b.eta_t[k]), bits(cell.t));
      EXPECT_EQ(bits(b.phase_eta_s[k]), bits(phase.s));
      EXPECT_EQ(bits(b.phase_eta_t[k]), bits(phase.t));
    }
  }
  EXPECT_GT(isotropic, 100);  // the generator reached the isotropic branch
}

// Layer stacks covering the vector kernels' branches and the scalar fallback of every kind.
std::vector<std::vector<Layer>> stacks() {
  std::vector<std::vector<Layer>> out;
  for (const StripeDirection d : {StripeDirection::kMajor, StripeDirection::kMinor})
    for (const PatternCoordinates c : {PatternCoordinates::kGlobal, PatternCoordinates::kCell})
      for (const FrequencyMode f : {FrequencyMode::kEven, FrequencyMode::kEigenvalue}) {
        Layer l = testing::layer_of<StripeLayer>();
        StripeLayer& s = as<StripeLayer>(l);
        s.direction = d, s.coordinates = c, s.scale.frequency = f;
        s.scale.period_px = 9, s.line_width = 0.35;
        s.background = {0, 0, 0, 0};  // alpha is the coverage
        s.scale.mapping = {1.0, 0.9, 0.246};
        out.push_back({l});
      }
  {  // Fig. 4c's stack: both fields' stripes coloured by τ_R over a colour layer, one multiplied
    Layer colour = testing::layer_of<ScalarColorLayer>();
    as<ScalarColorLayer>(colour).map = ColorMap::kBlueRed;
    as<ScalarColorLayer>(colour).lo = 0.1, as<ScalarColorLayer>(colour).hi = 1.4;
    Layer major = testing::layer_of<StripeLayer>(), minor = major;
    ScalarColorLayer by;
    by.scalar = Scalar::kLambda2, by.map = ColorMap::kCoolWarm, by.lo = -2, by.hi = 2;
    as<StripeLayer>(major).color.by_scalar = by;
    as<StripeLayer>(major).background = {0, 0, 0, 0};
    as<StripeLayer>(major).scale.frequency = FrequencyMode::kEigenvalue;
    as<StripeLayer>(minor).direction = StripeDirection::kMinor;
    minor.opacity = 0.6, minor.blend = BlendMode::kMultiply;
    out.push_back({colour, major, minor});
    for (const DegenerateCells rule : {DegenerateCells::kSkip, DegenerateCells::kNoise}) {
      major.degenerate = rule;
      colour.degenerate = rule;
      out.push_back({colour, major, minor});
    }
  }
  out.push_back({testing::layer_of<WeaveLayer>()});
  out.push_back({testing::layer_of<KnitLayer>()});
  out.push_back({testing::layer_of<ShearLayer>()});
  out.push_back({testing::layer_of<NoiseLayer>()});
  for (const DebugView v :
       {DebugView::kCellId, DebugView::kSt, DebugView::kEta, DebugView::kTauR}) {
    Layer l = testing::layer_of<DebugLayer>();
    as<DebugLayer>(l).view = v;
    out.push_back({testing::layer_of<StripeLayer>(), l});
  }
  return out;
}

TEST(ShadingBatch, EveryLayerShadesEachLaneAsTheScalarCode) {
  std::mt19937_64 rng(7);
  const std::vector<std::vector<Layer>> all = stacks();
  for (std::size_t k = 0; k < all.size(); ++k) {
    const std::vector<PreparedLayer> layers = prepared_without_overlays(all[k]);
    int covered = 0, partial = 0;  // lanes strictly between the stripes and the background
    for (int round = 0; round < 300; ++round) {
      ShadingBatch b = random_batch(rng);
      pad_and_analyse(b, 0.0123);
      LaneColors out;
      shade_layers(layers, b, out);
      for (int i = 0; i < b.count; ++i) {
        const Rgba want = shade_layers(layers, point_at(b, i));
        const auto j = static_cast<std::size_t>(i);
        ASSERT_EQ(bits(out.r[j]), bits(want.r)) << "stack " << k << " lane " << i;
        ASSERT_EQ(bits(out.g[j]), bits(want.g)) << "stack " << k << " lane " << i;
        ASSERT_EQ(bits(out.b[j]), bits(want.b)) << "stack " << k << " lane " << i;
        ASSERT_EQ(bits(out.a[j]), bits(want.a)) << "stack " << k << " lane " << i;
        ++covered;
        partial += want.a > 0 && want.a < 1;
      }
    }
    EXPECT_GT(covered, 1000) << "stack " << k;
    if (k < 8) {
      EXPECT_GT(partial, 50) << "stack " << k;  // antialiased edges were compared
    }
  }
}

}  // namespace
}  // namespace tl
