// Segmentation quality (issue 18): every line follows its own field, the one-point load's
// centre is one classified structure, and cells are wide enough to draw.
//
// The measures are tested on closed-form answers first (a straight line in a constant field,
// the width of a strip, the winding of known linear and quadratic fields), then asserted on the
// built-in fields and the FEM fixtures, where they are the acceptance criteria.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "common/grid_field.h"
#include "field/eigen2.h"
#include "segmentation/quality.h"
#include "sources/builtin_field.h"
#include "sources/read_field.h"
#include "topology/degenerate_clusters.h"
#include "topology/tensorline.h"

namespace tl {
namespace {

// A closed-form tensor field over the whole plane: T = [[α + s, β], [β, −α + s]].
class FormulaSource final : public TensorSource {
 public:
  explicit FormulaSource(std::function<std::pair<double, double>(Vec2)> ab) : ab_(std::move(ab)) {}
  std::optional<SymTensor2> sample(Vec2 p) const override {
    const auto [a, b] = ab_(p);
    return SymTensor2{1 + a, b, 1 - a};
  }

 private:
  std::function<std::pair<double, double>(Vec2)> ab_;
};

TEST(LineAlignment, StraightLineInAConstantFieldIsExact) {
  const TensorField2 field = testing::grid_field(5, {0, 0}, {1, 1}, [](Vec2) {
    return SymTensor2{2, 0, 1};  // major eigenvector x
  });
  SegLine along;
  along.points = {{0.1, 0.5}, {0.5, 0.5}, {0.9, 0.5}};
  along.field = EigenField::kMajor;
  LineAlignment a = line_alignment(field, {&along});
  EXPECT_EQ(a.lines, 1);
  EXPECT_NEAR(a.length, 0.8, 1e-12);
  EXPECT_NEAR(a.p99_degrees, 0, 1e-6);
  along.field = EigenField::kMinor;  // the same line labelled with the other field
  a = line_alignment(field, {&along});
  EXPECT_NEAR(a.p50_degrees, 90, 1e-6);
  EXPECT_NEAR(a.length_above_2_degrees, 1, 1e-12);
  // A 30° line against the x axis.
  SegLine tilted;
  tilted.points = {
      {0.1, 0.1},
      {0.1 + 0.5 * std::cos(std::numbers::pi / 6), 0.1 + 0.5 * std::sin(std::numbers::pi / 6)}};
  EXPECT_NEAR(line_alignment(field, {&tilted}).p99_degrees, 30, 1e-9);
  // Segments inside a capture disc are left out and counted apart.
  a = line_alignment(field, {&tilted}, {{{0.3, 0.2}, 0.5}});
  EXPECT_EQ(a.length, 0);
  EXPECT_NEAR(a.length_near_points, 0.5, 1e-12);
}

TEST(DegenerateClusters, WindingGivesTheIndexOfClosedFormFields) {
  const auto index2 = [](std::function<std::pair<double, double>(Vec2)> ab) {
    const FormulaSource src(std::move(ab));
    int w = 99;
    EXPECT_TRUE(winding_index2(src, {0, 0}, 0.1, 64, w));
    return w;
  };
  EXPECT_EQ(index2([](Vec2 p) { return std::pair{p.x, p.y}; }), 1);    // wedge
  EXPECT_EQ(index2([](Vec2 p) { return std::pair{p.x, -p.y}; }), -1);  // trisector
  // α + iβ = z²: index +1 (the major eigenvector is radial: a node).
  EXPECT_EQ(index2([](Vec2 p) { return std::pair{p.x * p.x - p.y * p.y, 2 * p.x * p.y}; }), 2);
  // α + iβ = −z²: a centre (major circumferential).
  EXPECT_EQ(index2([](Vec2 p) { return std::pair{p.y * p.y - p.x * p.x, -2 * p.x * p.y}; }), 2);
  // z·conj(z − 0.02): a wedge and a trisector 0.02 apart inside the loop cancel.
  EXPECT_EQ(index2([](Vec2 p) {
              const double re = p.x * (p.x - 0.02) + p.y * p.y, im = p.y * (p.x - 0.02) - p.x * p.y;
              return std::pair{re, im};
            }),
            0);
}

TEST(DegenerateClusters, ThreeWedgesOfANodeBecomeOneCentreWithSpokes) {
  // α + iβ = z², sampled on a grid whose linearization cannot hold an index +1 point; the
  // cluster it splits into is merged, classified +1 and given four spokes of the radial field.
  const FormulaSource src([](Vec2 p) { return std::pair{p.x * p.x - p.y * p.y, 2 * p.x * p.y}; });
  DegenerateSearch search;
  for (Vec2 p : {Vec2{0.004, 0}, Vec2{-0.004, 0.003}, Vec2{0.0, -0.004}}) {
    DegeneratePoint d = classify_degenerate_point(p, 1, 0, 0, 1);
    search.points.push_back(d);
  }
  DegeneratePoint far = classify_degenerate_point({0.5, 0.5}, 1, 0, 0, -1);  // a trisector
  search.points.push_back(far);
  merge_degenerate_clusters(src, search, {}, 0.005);
  ASSERT_EQ(search.points.size(), 2u);
  const DegeneratePoint& c = search.points[0];
  EXPECT_EQ(c.type, DegenerateType::kCentre);
  EXPECT_EQ(c.index2, 2);
  EXPECT_EQ(c.members.size(), 3u);
  EXPECT_NEAR(c.position.x, 0, 1e-12);
  EXPECT_GT(c.radius, 0.0075);  // outside its members by 1.5 edge lengths
  ASSERT_EQ(c.rays.size(), 4u);
  for (const DegenerateRay& r : c.rays) {
    EXPECT_TRUE(r.spoke);
    EXPECT_FALSE(r.separatrix);
    EXPECT_EQ(r.field, EigenField::kMajor);  // z²: the major eigenvector is radial
  }
  EXPECT_EQ(search.points[1].type, DegenerateType::kTrisector);  // untouched
  EXPECT_TRUE(search.points[1].members.empty());
}

TEST(Tensorline, AStartAcrossItsFieldStopsOffField) {
  const FormulaSource src([](Vec2) { return std::pair{0.5, 0.0}; });  // major x everywhere
  const std::vector<DegeneratePoint> none;
  const TensorlineTracer tracer(src, none, {});
  const Tensorline across = tracer.trace({0, 0}, {0, 1}, EigenField::kMajor);
  EXPECT_EQ(across.stop, StopReason::kOffField);
  EXPECT_EQ(across.points.size(), 1u);
  TensorlineParams p;
  p.max_length = 0.5;
  const Tensorline along = TensorlineTracer(src, none, p).trace({0, 0}, {1, 0}, EigenField::kMajor);
  EXPECT_EQ(along.stop, StopReason::kLengthCap);
  EXPECT_NEAR(along.points.back().y, 0, 1e-12);
}

// Eigenvectors that turn by 144° across a band ~0.01 wide around x = 0.3 (no isotropy: T is a
// rotated diag(2, 1)). A step larger than the band averages directions from both sides; the
// tracer must shrink it until every chord is within max_deviation_degrees of the field at its
// middle, which is what this checks, chord by chord.
class RotatingBandSource final : public TensorSource {
 public:
  std::optional<SymTensor2> sample(Vec2 p) const override {
    const double theta = 0.4 * std::numbers::pi * (1 + std::tanh((p.x - 0.3) / 0.002));
    const double c = std::cos(theta), s = std::sin(theta);
    return SymTensor2{2 * c * c + s * s, c * s, 2 * s * s + c * c};
  }
};

TEST(Tensorline, EveryChordFollowsItsFieldThroughARotatingBand) {
  const RotatingBandSource src;
  const std::vector<DegeneratePoint> none;
  TensorlineParams p;
  p.max_length = 1.0;
  p.initial_step = 0.05, p.max_step = 0.05, p.tolerance = 1e-4;
  const Tensorline l = TensorlineTracer(src, none, p).trace({0, 0}, {1, 0}, EigenField::kMajor);
  ASSERT_GT(l.points.size(), 10u);
  EXPECT_GT(l.points.back().y, 0.3);  // it turned with the field
  double worst = 0;
  for (std::size_t i = 0; i + 1 < l.points.size(); ++i) {
    const Vec2 d = l.points[i + 1] - l.points[i];
    const Eigen2 e = eigen_decompose(*src.sample(0.5 * (l.points[i] + l.points[i + 1])));
    worst = std::max(worst, std::acos(std::min(1.0, std::abs(dot(e.major, d)) / length(d))));
  }
  EXPECT_LE(worst * 180 / std::numbers::pi, p.max_deviation_degrees + 1e-9);
}

TEST(CellWidth, StripAndSquare) {
  // One rectangular cell w × L from the boundary loop of a grid field: width wL/(w + L).
  const TensorField2 field = testing::grid_field(3, {0, 0}, {1, 0.01}, [](Vec2) {
    return SymTensor2{2, 0, 1};
  });
  const Segmentation s = segment_field(field);
  ASSERT_EQ(s.cells.size(), 1u);
  EXPECT_NEAR(cell_mean_width(s, s.cells[0]), 0.01 / 1.01, 1e-12);
  const SegmentationQuality q = measure_segmentation_quality(field, s);
  EXPECT_DOUBLE_EQ(q.widths.domain_width, 1.0);
  EXPECT_EQ(q.widths.narrow, 1);  // 0.0099 < 1 % of 1
}

// ---- The acceptance criteria on the built-in fields and the FEM fixtures ----

struct Case {
  const char* name;
  TensorField2 field;
};

TensorField2 builtin(const char* load, const char* plane, int n) {
  BuiltinField b;
  b.load = load, b.plane = plane, b.resolution = std::to_string(n);
  return make_builtin_field(b);
}

TensorField2 tilted(int n) {
  BuiltinField b;
  b.plane_origin = {-1, -1, -0.2}, b.plane_u = {2, 0, -0.6}, b.plane_v = {0, 2, 0};
  b.resolution = std::to_string(n);
  return make_builtin_field(b);
}

// `p99_bound`: 2° on grids of 257² and finer; 2.5° at 97², where the refinement lines of the
// two-point load on the alternating-diagonal grid reach 2.39° (1.42° when every square was split
// along one diagonal; its separatrices 0.37°).
void expect_aligned(const char* name, const TensorField2& field, const Segmentation& s,
                    double p99_bound = 2.0) {
  const SegmentationQuality q = measure_segmentation_quality(field, s);
  std::printf("%s: alignment p50 %.4f° p99 %.4f° over %d lines; longest %d points\n", name,
              q.all.p50_degrees, q.all.p99_degrees, q.all.lines, q.longest_line_points);
  EXPECT_LE(q.all.p99_degrees, p99_bound) << name;
  EXPECT_LE(q.longest_line_points, 1000) << name;  // no crawling line
  for (const SegLine& l : s.lines) EXPECT_NE(l.stop, StopReason::kStepCollapse) << name;
}

void expect_wide(const char* name, const TensorField2& field, const Segmentation& s) {
  const CellWidths w = measure_segmentation_quality(field, s).widths;
  std::printf("%s: %d cells, %d narrower than 1 %% (%d of %d away from degenerate points)\n", name,
              w.cells, w.narrow, w.narrow_free, w.free_cells);
  EXPECT_LE(w.narrow_free, 0.10 * w.free_cells) << name;
}

TEST(SegmentationQuality, LinesFollowTheirFieldOnEveryBuiltInCut) {
  for (int n : {97, 257}) {
    for (const char* load : {"one-point", "two-point"}) {
      const TensorField2 f = builtin(load, "z=0.5", n);
      expect_aligned((std::string(load) + " z=0.5 " + std::to_string(n)).c_str(), f,
                     segment_field(f), n < 257 ? 2.5 : 2.0);
    }
    const TensorField2 y = builtin("two-point", "y=0", n);
    expect_aligned("two-point y=0", y, segment_field(y));
    const TensorField2 t = tilted(n);
    expect_aligned("two-point tilted", t, segment_field(t));
  }
}

TEST(SegmentationQuality, LinesFollowTheirFieldOnTheFemFixtures) {
  for (const char* file : {"fem/two_punches.vtk", "fem/plate_hole.vtk", "fem/lame_cylinder.vtk",
                           "fem/rotating_disk.vtk"}) {
    ReadOptions o;  // each has one stress-named array
    const TensorField2 f = read_tensor_field(std::string(TL_TEST_DATA) + "/" + file, o);
    expect_aligned(file, f, segment_field(f));
  }
}

// A real solver's isotropic centre (FreeFEM's rotating disk, tests/data/fem/rotating_disk.edp:
// σrr = σθθ only at r = 0, the hoop stress the major one): one index +1 structure, its four
// sectors the only degenerate cells.
TEST(SegmentationQuality, RotatingDiskCentreIsOneStructure) {
  const TensorField2 f = read_tensor_field(std::string(TL_TEST_DATA) + "/fem/rotating_disk.vtk");
  const Segmentation s = segment_field(f);
  ASSERT_EQ(s.degenerate.points.size(), 1u);
  EXPECT_EQ(s.degenerate.points[0].index2, 2);
  EXPECT_LT(length(s.degenerate.points[0].position), 0.05);
  int degenerate = 0;
  for (const Cell& c : s.cells) degenerate += c.cls == CellClass::kDegenerate;
  EXPECT_EQ(degenerate, 4);
  expect_wide("rotating disk", f, s);
}

TEST(SegmentationQuality, FewNarrowCellsAt257And513) {
  for (int n : {257, 513})
    for (const char* load : {"one-point", "two-point"}) {
      const TensorField2 f = builtin(load, "z=0.5", n);
      const Segmentation s = segment_field(f);
      expect_wide((std::string(load) + " " + std::to_string(n)).c_str(), f, s);
      expect_aligned((std::string(load) + " " + std::to_string(n)).c_str(), f, s);
    }
}

TEST(SegmentationQuality, OnePointCentreIsOneStructureAndOnlyItsCellsAreDegenerate) {
  for (int n : {97, 257}) {
    const TensorField2 f = builtin("one-point", "z=0.5", n);
    const Segmentation s = segment_field(f);
    ASSERT_EQ(s.degenerate.points.size(), 1u) << n;
    const DegeneratePoint& c = s.degenerate.points[0];
    EXPECT_EQ(c.type, DegenerateType::kCentre) << n;
    EXPECT_EQ(c.index2, 2) << n;
    EXPECT_GE(c.members.size(), 1u) << n;      // the wedge(s) the grid splits it into
    EXPECT_LT(length(c.position), 0.01) << n;  // on the load's axis
    int separatrices = 0;
    for (const SegLine& l : s.lines) separatrices += l.origin == LineOrigin::kSeparatrix;
    EXPECT_EQ(separatrices, 0) << n;  // a centre has none
    // Degenerate cells are the ones touching the centre, and only near it: the innermost
    // sectors, within 0.15 of the axis (0.06 at 97², 0.11 at 257²; the domain is 2 wide).
    int degenerate = 0;
    for (const Cell& cell : s.cells)
      if (cell.cls == CellClass::kDegenerate) {
        ++degenerate;
        EXPECT_EQ(cell.degenerate_points, std::vector<int>{0});
        for (const Vec2& q : cell_polygon(s, cell)) EXPECT_LT(length(q - c.position), 0.15) << n;
      }
    EXPECT_EQ(degenerate, 4) << n;  // the four sectors between the spokes
  }
}

}  // namespace
}  // namespace tl
