// The renderer's field triangle records (render/field_records.h): the locator's triangle for
// every point whatever the hint, weights that are the locator's to rounding and a pure function
// of the point, and the linear field reproduced.
#include <gtest/gtest.h>

#include <random>
#include <utility>

#include "common/grid_field.h"
#include "render/field_records.h"

namespace tl {
namespace {

// A linear tensor field on a grid over [−1, 1]²: interpolation reproduces it exactly.
SymTensor2 linear_tensor(Vec2 p) {
  return {1 + 2 * p.x - p.y, 0.5 * p.x + 3 * p.y, -p.x + 0.25 * p.y - 2};
}

bool same_record(const FieldRecord& a, const FieldRecord& b) {
  bool same = a.origin == b.origin && a.grad_w1 == b.grad_w1 && a.grad_w2 == b.grad_w2;
  for (std::size_t k = 0; k < 3; ++k)
    same = same && a.tensor[k].xx == b.tensor[k].xx && a.tensor[k].xy == b.tensor[k].xy &&
           a.tensor[k].yy == b.tensor[k].yy;
  return same;
}

TEST(FieldRecords, LocateIsTheLocatorsTriangleWithWeightsOfThePointAlone) {
  const TensorField2 f = testing::grid_field(13, {-1, -1}, {1, 1}, linear_tensor);
  const PointLocator locator(f.mesh);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.2, 1.2);
  std::uniform_int_distribution<uint32_t> tri(0, static_cast<uint32_t>(f.mesh.triangles.size()));
  uint32_t running = UINT32_MAX;
  FieldRecord running_record;
  int inside = 0, walked = 0;
  for (int k = 0; k < 20000; ++k) {
    Vec2 p{u(rng), u(rng)};
    if (k % 2) p.x = std::round(p.x * 6) / 6;  // on grid lines, where triangles share points
    const std::optional<PointLocation> plain = locator.locate(p);
    // A hint far off, the last answer and one a few triangles away (the walk).
    const std::optional<PointLocation> near =
        locator.locate({p.x + 0.4 * u(rng), p.y + 0.4 * u(rng)});
    uint32_t far_hint = tri(rng), near_hint = near ? near->triangle : UINT32_MAX;
    FieldRecord far_record, near_record;
    if (far_hint < f.mesh.triangles.size()) far_record = field_record(f, far_hint);
    if (near) near_record = field_record(f, near_hint);
    walked += near && plain && near->triangle != plain->triangle;
    for (auto [hint, record] : {std::pair{&far_hint, &far_record},
                                {&running, &running_record},
                                {&near_hint, &near_record}}) {
      const std::optional<PointLocation> at = locate(f, locator, p, *hint, *record);
      ASSERT_EQ(at.has_value(), plain.has_value());
      if (!plain) continue;
      EXPECT_EQ(at->triangle, plain->triangle) << p.x << " " << p.y;
      EXPECT_EQ(*hint, plain->triangle);
      const FieldRecord answer = field_record(f, plain->triangle);
      EXPECT_EQ(at->bary, weights(answer, p));    // whatever the hint
      EXPECT_TRUE(same_record(*record, answer));  // the answer's record kept
      for (std::size_t c = 0; c < 3; ++c) EXPECT_NEAR(at->bary[c], plain->bary[c], 1e-13);
      const SymTensor2 want = linear_tensor(p), got = tensor_at(*record, at->bary);
      EXPECT_NEAR(got.xx, want.xx, 1e-12);
      EXPECT_NEAR(got.xy, want.xy, 1e-12);
      EXPECT_NEAR(got.yy, want.yy, 1e-12);
    }
    inside += plain.has_value();
  }
  EXPECT_GT(inside, 10000);
  EXPECT_GT(walked, 1000);
}

TEST(FieldRecords, WeightsAreTheLocatorsOnAnIrregularMesh) {
  // Vertices jittered: triangles of every shape and orientation, none of them axis-aligned.
  TensorField2 f = testing::grid_field(9, {0, 0}, {1, 1}, linear_tensor);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> jitter(-0.04, 0.04);
  for (Vec2& p : f.mesh.points) p = {p.x + jitter(rng), p.y + jitter(rng)};
  const PointLocator locator(f.mesh);
  for (uint32_t t = 0; t < f.mesh.triangles.size(); ++t) {
    const auto& tri = f.mesh.triangles[t];
    for (std::size_t c = 0; c < 3; ++c) {  // at each corner its own weight is 1, the others 0
      const std::array<double, 3> w = weights(field_record(f, t), f.mesh.points[tri[c]]);
      for (std::size_t k = 0; k < 3; ++k) EXPECT_NEAR(w[k], c == k ? 1.0 : 0.0, 1e-12);
    }
    const Vec2 centroid =
        (1.0 / 3) * (f.mesh.points[tri[0]] + f.mesh.points[tri[1]] + f.mesh.points[tri[2]]);
    uint32_t hint = t;
    FieldRecord record = field_record(f, t);
    const auto at = locate(f, locator, centroid, hint, record);
    ASSERT_TRUE(at);
    EXPECT_EQ(at->triangle, t);
    for (double w : at->bary) EXPECT_NEAR(w, 1.0 / 3, 1e-12);
  }
}

}  // namespace
}  // namespace tl
