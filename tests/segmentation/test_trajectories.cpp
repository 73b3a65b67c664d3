// Principal stress trajectories (trajectories.h) on the built-in loads, against issue 38's
// criteria: every segment within 1° of its field's eigenvector at its midpoint (p99), neighbours
// within [0.5, 2] × the separation over 90 % of their length, no two lines of one field
// crossing; the same lines whatever the stress unit; and the .vtp / .csv files.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "segmentation/quality.h"
#include "segmentation/trajectories.h"
#include "sources/builtin_field.h"

namespace tl {
namespace {

TensorField2 builtin(const char* load, int n) {
  BuiltinField b;
  b.load = load, b.resolution = std::to_string(n);
  return make_builtin_field(b);
}

std::vector<Tensorline> of_field(const Trajectories& t, EigenField f) {
  std::vector<Tensorline> out;
  for (const Tensorline& l : t.lines)
    if (l.field == f) out.push_back(l);
  return out;
}

LineAlignment alignment(const TensorField2& field, const Segmentation& seg,
                        const std::vector<Tensorline>& lines) {
  std::vector<SegLine> seg_lines;
  for (const Tensorline& l : lines)
    seg_lines.push_back({l.points, LineOrigin::kRefinement, l.field});
  std::vector<const SegLine*> refs;
  for (const SegLine& l : seg_lines) refs.push_back(&l);
  std::vector<CaptureDisc> discs;  // the tracer's capture radius, as the separatrices' measure
  for (const DegeneratePoint& d : seg.degenerate.points)
    discs.push_back({d.position, seg.tensorline.snap_radius});
  return line_alignment(field, refs, discs);
}

TEST(Trajectories, FollowTheFieldEvenlySpacedAndNeverCrossOnTheBuiltInLoads) {
  for (const char* load : {"one-point", "two-point", "cantilever"}) {
    const TensorField2 field = builtin(load, 129);
    const Segmentation seg = segment_field(field);
    TrajectoryParams p;
    p.separation = 0.04;
    const Trajectories t = trace_trajectories(field, seg, p);
    for (EigenField f : {EigenField::kMajor, EigenField::kMinor}) {
      const std::vector<Tensorline> lines = of_field(t, f);
      const LineAlignment a = alignment(field, seg, lines);
      const double spaced = fraction_spaced_within(lines, t.separation, 0.5, 2);
      std::printf("%s %s: %zu lines, p99 %.3f°, %.1f %% spaced within [0.5, 2] d_sep\n", load,
                  to_string(f), lines.size(), a.p99_degrees, 100 * spaced);
      EXPECT_GE(lines.size(), 10u) << load;
      EXPECT_LE(a.p99_degrees, 1.0) << load << " " << to_string(f);
      EXPECT_GE(spaced, 0.9) << load << " " << to_string(f);
      EXPECT_FALSE(any_lines_cross(lines)) << load << " " << to_string(f);
    }
  }
}

TEST(Trajectories, TheSameLinesInPaAsInMPa) {
  TensorField2 mpa = builtin("two-point", 97), pa = mpa;
  for (SymTensor2& s : pa.tensors) s = {1e6 * s.xx, 1e6 * s.xy, 1e6 * s.yy};
  TrajectoryParams p;
  p.separation = 0.05;
  const Trajectories a = trace_trajectories(mpa, segment_field(mpa), p);
  const Trajectories b = trace_trajectories(pa, segment_field(pa), p);
  ASSERT_EQ(a.lines.size(), b.lines.size());
  for (std::size_t i = 0; i < a.lines.size(); ++i) {
    ASSERT_EQ(a.lines[i].points.size(), b.lines[i].points.size()) << i;
    for (std::size_t k = 0; k < a.lines[i].points.size(); ++k)
      EXPECT_NEAR(length(a.lines[i].points[k] - b.lines[i].points[k]), 0, 1e-9);
  }
}

std::string read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(Trajectories, WrittenAsCsvAndVtpAndRefusedOtherwise) {
  Trajectories t;
  t.lines.resize(2);
  t.lines[0].points = {{0, 0}, {1, 0.5}};
  t.lines[1].field = EigenField::kMinor;
  t.lines[1].points = {{0.25, 0}, {0.25, 1}, {0.5, 1}};
  const std::string dir = ::testing::TempDir();
  write_trajectories(t, dir + "/t.csv");
  EXPECT_EQ(read(dir + "/t.csv"),
            "line,field,point,x,y\n0,major,0,0,0\n0,major,1,1,0.5\n1,minor,0,0.25,0\n"
            "1,minor,1,0.25,1\n1,minor,2,0.5,1\n");
  write_trajectories(t, dir + "/t.vtp");
  const std::string vtp = read(dir + "/t.vtp");
  EXPECT_NE(vtp.find("<VTKFile type=\"PolyData\""), std::string::npos);
  EXPECT_NE(vtp.find("NumberOfPoints=\"5\" NumberOfLines=\"2\""), std::string::npos);
  EXPECT_THROW(write_trajectories(t, dir + "/t.vtu"), InputError);
}

}  // namespace
}  // namespace tl
