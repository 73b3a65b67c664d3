// Cells of the built-in fields: they tile the domain, quad cells really alternate major and
// minor sides that follow the eigenvectors, refinement meets its criteria, and the result is
// deterministic and cached faithfully.
#include <gtest/gtest.h>

#include <tbb/global_control.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <random>

#include "core/error.h"
#include "field/eigen2.h"
#include "field/geometry2.h"
#include "field/point_locator.h"
#include "segmentation/cache.h"
#include "segmentation/export.h"
#include "segmentation/params_json.h"
#include "sources/plane_cut.h"

namespace tl {
namespace {

TensorField2 two_point(const char* plane, int n) {
  return sample_plane_cut(two_point_load(), parse_axis_plane(plane, 1.0), n, n);
}

bool cell_contains(const Segmentation& s, const Cell& c, Vec2 p) {
  std::vector<std::vector<Vec2>> loops = {cell_polygon(s, c)};
  for (const auto& h : c.holes) loops.push_back(chain_loop_polygon(s, h));
  return point_in_loops(loops, p);
}

const Segmentation& two_point_z() {
  static const TensorField2 field = two_point("z=0.5", 97);
  static const Segmentation s = segment_field(field);
  return s;
}

TEST(Segmentation, CellsTileTheDomain) {
  const Segmentation& s = two_point_z();
  double area = 0;
  for (const Cell& c : s.cells) {
    EXPECT_GT(c.area, 0);
    area += c.area;
  }
  EXPECT_NEAR(area, 4.0, 4e-9);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-0.999, 0.999);
  for (int k = 0; k < 300; ++k) {
    const Vec2 p{u(rng), u(rng)};
    int holders = 0;
    for (const Cell& c : s.cells) holders += cell_contains(s, c, p);
    EXPECT_EQ(holders, 1) << p.x << ", " << p.y;
  }
}

// The angle in degrees between a segment and the eigenvector of its own field at its midpoint.
double angle_to_field(const TensorField2& field, const PointLocator& locator, Vec2 a, Vec2 b,
                      SideKind kind) {
  const auto t = interpolate(field, locator, 0.5 * (a + b));
  if (!t) return -1;
  const Eigen2 e = eigen_decompose(*t);
  const Vec2 v = kind == SideKind::kMajor ? e.major : e.minor, d = b - a;
  return std::acos(std::min(1.0, std::abs(dot(v, d)) / length(d))) * 180 / std::numbers::pi;
}

TEST(Segmentation, QuadCellsAlternateAndFollowTheEigenvectors) {
  const TensorField2 field = two_point("z=0.5", 97);
  const Segmentation s = segment_field(field);
  const PointLocator locator(field.mesh);
  int quads = 0;
  std::vector<std::pair<double, double>> angles;  // (degrees, segment length)
  double total = 0;
  for (const Cell& c : s.cells) {
    if (c.cls != CellClass::kQuad) continue;
    ++quads;
    ASSERT_EQ(c.sides.size(), 4u);
    EXPECT_TRUE(c.holes.empty());
    EXPECT_TRUE(c.degenerate_points.empty());
    for (int i = 0; i < 4; ++i) {
      EXPECT_NE(c.sides[i].kind, SideKind::kBoundary);
      EXPECT_NE(c.sides[i].kind, c.sides[(i + 1) % 4].kind);
      // Each segment of a side runs along its own field's eigenvector: every one is checked
      // (a mean would hide a line that crosses its field).
      const auto& pts = c.sides[i].points;
      for (std::size_t k = 0; k + 1 < pts.size(); ++k) {
        const double len = length(pts[k + 1] - pts[k]);
        if (len < 1e-6) continue;
        const double deg = angle_to_field(field, locator, pts[k], pts[k + 1], c.sides[i].kind);
        if (deg < 0) continue;
        angles.push_back({deg, len});
        total += len;
        // A line crossing its field (the one-point failure of issue 18 is 90°) fails here.
        EXPECT_LT(deg, 30.0) << "cell " << c.id << " side " << i << " segment " << k;
      }
    }
  }
  EXPECT_GT(quads, 50);
  ASSERT_GT(angles.size(), 100u);
  std::sort(angles.begin(), angles.end());
  double below = 0, p99 = 0;
  for (const auto& [deg, len] : angles)
    if ((below += len) >= 0.99 * total) {
      p99 = deg;
      break;
    }
  std::printf("quad sides: %zu segments, length-weighted p99 %.3f deg, max %.3f deg\n",
              angles.size(), p99, angles.back().first);
  // Measured at 97²: p99 5.1°, max 22° — short segments near the x axis between the loads,
  // where the field turns fast. Issue 18 asks for p99 ≤ 2°; until then this bound guards the
  // present quality.
  EXPECT_LT(p99, 6.0);
}

// The degenerate points of the two-point load at z = 0.5, found on the mesh, against an
// independent solution of α = β = 0 on the closed-form field (Newton's method on the analytic
// Boussinesq stress from a grid of seeds, no mesh): the same number, each within a grid step,
// of the type the analytic Jacobian gives (δ > 0 wedge, δ < 0 trisector).
TEST(Segmentation, DegeneratePointsMatchTheClosedFormField) {
  const CubeLoadCase loads = two_point_load();
  const PlaneCut cut = parse_axis_plane("z=0.5", 1.0);
  const auto alpha_beta = [&](Vec2 p) {
    const SymTensor2 t = in_plane_part(loads.stress_at(cut.frame.to_world(p)), cut.frame);
    return Vec2{t.alpha(), t.beta()};
  };
  struct Analytic {
    Vec2 p;
    double delta;
  };
  std::vector<Analytic> analytic;
  const double h = 1e-6;
  for (int j = 0; j < 40; ++j)
    for (int i = 0; i < 40; ++i) {
      Vec2 p{-0.975 + 0.05 * i, -0.975 + 0.05 * j};
      bool converged = false;
      double a = 0, b = 0, c = 0, d = 0;
      for (int it = 0; it < 50 && std::abs(p.x) < 1 && std::abs(p.y) < 1; ++it) {
        const Vec2 f = alpha_beta(p);
        const Vec2 fx = alpha_beta({p.x + h, p.y}), fy = alpha_beta({p.x, p.y + h});
        a = (fx.x - f.x) / h, b = (fy.x - f.x) / h, c = (fx.y - f.y) / h, d = (fy.y - f.y) / h;
        const double det = a * d - b * c;
        if (det == 0) break;
        const Vec2 step{(d * f.x - b * f.y) / det, (a * f.y - c * f.x) / det};
        p = p - step;
        if (length(step) < 1e-12) {
          converged = true;
          break;
        }
      }
      if (!converged || std::abs(p.x) >= 0.999 || std::abs(p.y) >= 0.999) continue;
      bool known = false;
      for (const Analytic& q : analytic) known |= length(q.p - p) < 1e-6;
      if (!known) analytic.push_back({p, a * d - b * c});
    }
  const Segmentation& s = two_point_z();
  ASSERT_EQ(s.degenerate.points.size(), analytic.size());
  const double grid_step = 2.0 / 96;
  for (const Analytic& q : analytic) {
    const DegeneratePoint* nearest = nullptr;
    for (const DegeneratePoint& m : s.degenerate.points)
      if (!nearest || length(m.position - q.p) < length(nearest->position - q.p)) nearest = &m;
    ASSERT_TRUE(nearest);
    EXPECT_LT(length(nearest->position - q.p), grid_step)
        << "analytic point (" << q.p.x << ", " << q.p.y << ")";
    EXPECT_EQ(nearest->type, q.delta > 0 ? DegenerateType::kWedge : DegenerateType::kTrisector);
  }
  int wedges = 0;
  for (const Analytic& q : analytic) wedges += q.delta > 0;
  std::printf("closed form: %zu degenerate points, %d wedges\n", analytic.size(), wedges);
}

TEST(Segmentation, RefinementMeetsItsCriteria) {
  const TensorField2 field = two_point("z=0.5", 65);
  SegmentationParams p;
  p.refine.max_iterations = 64;
  p.refine.accuracy = 0.3;
  const Segmentation s = segment_field(field, p);
  ASSERT_EQ(p.refine.scalars, (std::vector<Scalar>{Scalar::kTauR, Scalar::kTau}));
  // τ_R against its range over the field (with the field scale's A), τ against λ_ref: the
  // cells' scalars are those of the scaled field, τ in units of λ_ref.
  double range_lo = 1e300, range_hi = -1e300;
  for (const SymTensor2& t : field.tensors) {
    const double v = scalar_value(Scalar::kTauR, t, s.scale.relative_shear_constant);
    range_lo = std::min(range_lo, v), range_hi = std::max(range_hi, v);
  }
  const auto variation = [&](const Cell& c) {
    return std::max((c.scalar_max[0] - c.scalar_min[0]) / (range_hi - range_lo),
                    c.scalar_max[1] - c.scalar_min[1]);
  };
  int unresolved = 0;
  for (const Cell& c : s.cells) {
    if (variation(c) <= p.refine.accuracy + 1e-6) continue;
    if (c.area < s.stats.min_area || c.split_refused) continue;
    ++unresolved;
  }
  // Every cell meets the accuracy, or is below the size limit, or had its split refused.
  EXPECT_EQ(unresolved, 0) << "of " << s.cells.size();
  // Without refinement the variation is far larger.
  SegmentationParams none = p;
  none.refine.max_iterations = 0;
  const Segmentation raw = segment_field(field, none);
  double worst = 0;
  for (const Cell& c : raw.cells) worst = std::max(worst, variation(c));
  EXPECT_GT(worst, 0.9);
  EXPECT_LT(raw.cells.size(), s.cells.size());
}

TEST(Segmentation, ResolutionAndUniformityCriteria) {
  const TensorField2 field = two_point("z=0.5", 65);
  SegmentationParams p;
  p.refine.max_area = 0.05;
  p.refine.max_iterations = 32;
  const Segmentation sized = segment_field(field, p);
  for (const Cell& c : sized.cells)
    EXPECT_TRUE(c.area <= p.refine.max_area || c.split_refused || c.area < sized.stats.min_area)
        << "cell " << c.id << " area " << c.area;
  // Elongation of each cell from its polygon's second moments (a close stand-in for the
  // vertices' moments the rule uses).
  const auto aspect = [&](const Segmentation& s, const Cell& c) {
    const auto poly = cell_polygon(s, c);
    Vec2 m{0, 0};
    for (const Vec2& q : poly) m = m + q;
    m = (1.0 / static_cast<double>(poly.size())) * m;
    double sxx = 0, sxy = 0, syy = 0;
    for (const Vec2& q : poly)
      sxx += (q.x - m.x) * (q.x - m.x), sxy += (q.x - m.x) * (q.y - m.y),
          syy += (q.y - m.y) * (q.y - m.y);
    const Eigen2 e = eigen_decompose({sxx, sxy, syy});
    return std::sqrt(e.lambda1 / std::max(e.lambda2, 1e-300));
  };
  // The criterion on its own: without the line separation and sliver merging that keep the
  // default cells wide (and so rarely elongated).
  SegmentationParams dense;
  dense.refine.min_separation = 0;
  dense.refine.sliver_width = 0;
  dense.refine.max_aspect = 0;
  SegmentationParams u = dense;
  u.refine.max_aspect = 4;
  u.refine.max_iterations = 32;
  const Segmentation uniform = segment_field(field, u);
  const Segmentation plain = segment_field(field, dense);
  int elongated_uniform = 0, elongated_plain = 0;
  for (const Cell& c : uniform.cells)
    elongated_uniform +=
        aspect(uniform, c) > 8 && !c.split_refused && c.area >= uniform.stats.min_area;
  for (const Cell& c : plain.cells)
    elongated_plain += aspect(plain, c) > 8 && c.area >= plain.stats.min_area;
  EXPECT_LT(elongated_uniform, elongated_plain);
}

std::string report_without_timings(const Segmentation& s) {
  nlohmann::json j = segmentation_report(s, {});
  j.erase("timings");
  return j.dump();
}

TEST(Segmentation, SameResultWithOneAndTwoThreads) {
  const TensorField2 field = two_point("z=0.5", 65);
  std::string one, two;
  {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, 1);
    one = report_without_timings(segment_field(field));
  }
  {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, 2);
    two = report_without_timings(segment_field(field));
  }
  EXPECT_EQ(one, two);
}

struct Counts {
  int wedges = 0, trisectors = 0, centres = 0, cells = 0, quads = 0, separatrices = 0;
};

Counts count(const Segmentation& s) {
  Counts c;
  for (const auto& p : s.degenerate.points)
    (p.type == DegenerateType::kWedge       ? c.wedges
     : p.type == DegenerateType::kTrisector ? c.trisectors
                                            : c.centres) += 1;
  for (const auto& cell : s.cells) c.quads += cell.cls == CellClass::kQuad, c.cells += 1;
  for (const auto& l : s.lines) c.separatrices += l.origin == LineOrigin::kSeparatrix;
  return c;
}

// Regression figures: a change in any of them should be a decision, not an accident.
// (Two-point load, 97² vertices; see docs/segmentation.md.)
TEST(Segmentation, BuiltInFieldsSegmentWithKnownCounts) {
  const Counts z = count(two_point_z());
  EXPECT_EQ(z.wedges, 4);
  EXPECT_EQ(z.trisectors, 1);
  RecordProperty("two_point_z_cells", z.cells);
  const Counts y = count(segment_field(two_point("y=0", 97)));
  const Counts one = count(
      segment_field(sample_plane_cut(one_point_load(), parse_axis_plane("z=0.5", 1.0), 97, 97)));
  std::printf(
      "counts: two-point z %d/%d cells %d quads %d sep %d; y %d/%d cells %d quads %d; one-point "
      "%d/%d cells %d quads %d\n",
      z.wedges, z.trisectors, z.cells, z.quads, z.separatrices, y.wedges, y.trisectors, y.cells,
      y.quads, one.wedges, one.trisectors, one.cells, one.quads);
  EXPECT_EQ(z.cells, TL_EXPECT_TWO_POINT_Z_CELLS);
  EXPECT_EQ(z.quads, TL_EXPECT_TWO_POINT_Z_QUADS);
  EXPECT_EQ(y.cells, TL_EXPECT_TWO_POINT_Y_CELLS);
  EXPECT_EQ(one.cells, TL_EXPECT_ONE_POINT_CELLS);
  // The one-point load's centre is an index +1 point, unstable under linear interpolation: the
  // 97² grid (a vertex right on the axis) splits it into wedges close together, which are
  // merged into one centre (degenerate_clusters.h).
  EXPECT_EQ(one.wedges, 0);
  EXPECT_EQ(one.trisectors, 0);
  EXPECT_EQ(one.centres, 1);
  EXPECT_EQ(y.wedges + y.trisectors, 0);
}

TEST(SegmentationCache, RoundTripAndCorruption) {
  const Segmentation& s = two_point_z();
  const auto dir =
      std::filesystem::temp_directory_path() / ("tl-cache-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "seg.bin").string();
  save_segmentation(s, path, "0123456789abcdef");
  std::string why;
  const auto back = load_segmentation(path, "0123456789abcdef", why);
  ASSERT_TRUE(back) << why;
  EXPECT_EQ(report_without_timings(*back), report_without_timings(s));
  EXPECT_FALSE(load_segmentation(path, "fedcba9876543210", why));
  EXPECT_EQ(why, "made for other inputs");
  {  // flip one payload byte
    std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(200);
    char c;
    f.read(&c, 1);
    f.seekp(200);
    c = static_cast<char>(c ^ 0x55);
    f.write(&c, 1);
  }
  EXPECT_FALSE(load_segmentation(path, "0123456789abcdef", why));
  EXPECT_NE(why.find("checksum"), std::string::npos) << why;
  std::filesystem::resize_file(path, 100);
  EXPECT_FALSE(load_segmentation(path, "0123456789abcdef", why));
  std::filesystem::remove_all(dir);
  // A changed parameter changes the key.
  const TensorField2 f = two_point("z=0.5", 17);
  SegmentationParams p;
  const std::string k1 = segmentation_cache_key(f, p);
  p.refine.accuracy = 0.3;
  EXPECT_NE(k1, segmentation_cache_key(f, p));
  EXPECT_EQ(k1, segmentation_cache_key(f, SegmentationParams{}));
  EXPECT_EQ(k1, segmentation_cache_key(digest_field(f), SegmentationParams{}));
  // A changed tensor changes the field's digest, and so every key made from it.
  TensorField2 g = f;
  g.tensors[5].xy += 1e-9;
  EXPECT_NE(digest_field(g).hash, digest_field(f).hash);
  EXPECT_NE(k1, segmentation_cache_key(g, SegmentationParams{}));
}

TEST(SegmentationParams, ConfigErrorsNameTheKey) {
  const auto error_of = [](const char* text) -> std::string {
    try {
      read_segmentation_params(nlohmann::json::parse(text), "seg.json");
    } catch (const InputError& e) {
      return e.what();
    }
    return "no error";
  };
  EXPECT_NE(error_of(R"({"refine": {"acuracy": 0.2}})")
                .find("refine.acuracy: unknown key. Fix: did you mean \"accuracy\"?"),
            std::string::npos)
      << error_of(R"({"refine": {"acuracy": 0.2}})");
  EXPECT_NE(error_of(R"({"refine": {"max_iterations": -4}})")
                .find("seg.json:refine.max_iterations: expected a non-negative integer"),
            std::string::npos);
  EXPECT_NE(
      error_of(R"({"refine": {"scalars": ["tauR", "lamda1"]}})").find("did you mean \"lambda1\"?"),
      std::string::npos);
  EXPECT_NE(error_of(R"({"refine": 3})").find("refine: expected an object"), std::string::npos);
  const SegmentationParams p = read_segmentation_params(
      nlohmann::json::parse(R"({"refine": {"accuracy": 0.4, "scalars": ["tau", "det"]}})"), "x");
  EXPECT_EQ(p.refine.accuracy, 0.4);
  ASSERT_EQ(p.refine.scalars.size(), 2u);
  EXPECT_EQ(p.refine.scalars[1], Scalar::kDet);
  // The JSON form reads back into the same parameters.
  EXPECT_EQ(to_json(read_segmentation_params(to_json(p), "x")), to_json(p));
}

}  // namespace
}  // namespace tl
