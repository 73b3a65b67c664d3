// The render's local origin (field/local_origin.h): 0 for domains near the origin, a round
// number for far ones, and the files' matrices in the field's own coordinates.
#include "field/local_origin.h"

#include <gtest/gtest.h>

namespace tl {
namespace {

TriMesh2 box_mesh(Vec2 lo, Vec2 hi) {
  return {{lo, {hi.x, lo.y}, hi, {lo.x, hi.y}}, {{0, 1, 2}, {0, 2, 3}}};
}

TEST(LocalOrigin, ZeroForDomainsNearTheOrigin) {
  for (const auto& [lo, hi] : {std::pair<Vec2, Vec2>{{-1, -1}, {1, 1}},
                               {{0, 0}, {10, 1}},  // the cantilever
                               {{0.2, 0.1}, {0.9, 0.4}},
                               {{-3, 5}, {3, 6}}}) {
    const Vec2 c = local_origin(box_mesh(lo, hi));
    EXPECT_EQ(c.x, 0) << lo.x << " " << hi.x;
    EXPECT_EQ(c.y, 0) << lo.y << " " << hi.y;
  }
}

TEST(LocalOrigin, ARoundNumberNearAFarDomainsCentre) {
  const Vec2 c = local_origin(box_mesh({1e6 - 1, -1}, {1e6 + 1, 1}));
  EXPECT_EQ(c.x, 1e6);
  EXPECT_EQ(c.y, 0);
  // UTM-like: a 300 m site at easting 500 km, northing 5 000 km; within an extent of the centre.
  const Vec2 utm = local_origin(box_mesh({500100, 5000200}, {500400, 5000350}));
  EXPECT_LE(std::abs(utm.x - 500250), 512);
  EXPECT_LE(std::abs(utm.y - 5000275), 512);
  EXPECT_EQ(std::fmod(utm.x, 512), 0);  // a multiple of the power of two above the extent
  TriMesh2 moved = box_mesh({500100, 5000200}, {500400, 5000350});
  translate_points(moved, {-utm.x, -utm.y});
  for (const Vec2& p : moved.points) EXPECT_LT(std::max(std::abs(p.x), std::abs(p.y)), 600);
}

TEST(LocalOrigin, MatricesSpeakTheFieldsCoordinates) {
  // A local matrix: scale 2, then translate (3, 4); in field coordinates it must map p to
  // what the local one maps p − c to.
  const std::array<double, 16> local = {2, 0, 0, 3, 0, 2, 0, 4, 0, 0, 1, 0, 0, 0, 0, 1};
  const Vec2 c{1e9, -5e8};
  const std::array<double, 16> m = from_field_coordinates(local, c);
  const Vec2 p{1e9 + 0.25, -5e8 - 0.5};
  EXPECT_EQ(m[0] * p.x + m[1] * p.y + m[3], 2 * (p.x - c.x) + 3);
  EXPECT_EQ(m[4] * p.x + m[5] * p.y + m[7], 2 * (p.y - c.y) + 4);
  EXPECT_EQ(m[15], 1);
}

}  // namespace
}  // namespace tl
