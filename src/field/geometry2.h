// geometry2.h — the one home of elementary planar geometry shared by the stages: even-odd
// point-in-polygon over several loops (an outer boundary and its holes), closest points and
// distances to segments and polylines, signed area, axis-aligned bounding boxes.
//
//   closest_point_on_segment({0, 1}, {-1, 0}, {1, 0})  == Vec2{0, 0}
//   distance_to_segment({0, 1}, {-1, 0}, {1, 0})       == 1
//   signed_area({{0, 0}, {1, 0}, {0, 1}})               == 0.5 (counter-clockwise)
//   bounding_box(mesh.points).longer_side()             the domain's extent
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "field/vec.h"

namespace tl {

inline bool point_in_polygon(const std::vector<Vec2>& polygon, Vec2 p) {
  bool inside = false;
  for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++)
    if ((polygon[i].y > p.y) != (polygon[j].y > p.y) &&
        p.x < (polygon[j].x - polygon[i].x) * (p.y - polygon[i].y) / (polygon[j].y - polygon[i].y) +
                  polygon[i].x)
      inside = !inside;
  return inside;
}

// Even-odd rule over all loops: inside the outer loop and outside every hole.
inline bool point_in_loops(const std::vector<std::vector<Vec2>>& loops, Vec2 p) {
  bool inside = false;
  for (const auto& loop : loops) inside ^= point_in_polygon(loop, p);
  return inside;
}

// The point of segment ab closest to p (a itself when the segment has no length).
inline Vec2 closest_point_on_segment(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double len2 = dot(ab, ab);
  const double t = len2 > 0 ? std::clamp(dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return a + t * ab;
}

inline double distance_to_segment(Vec2 p, Vec2 a, Vec2 b) {
  return length(p - closest_point_on_segment(p, a, b));
}

// Distance to the nearest segment of an open polyline (1e300 when it has no segment).
inline double distance_to_polyline(Vec2 p, const std::vector<Vec2>& line) {
  double best = 1e300;
  for (std::size_t i = 0; i + 1 < line.size(); ++i)
    best = std::min(best, distance_to_segment(p, line[i], line[i + 1]));
  return best;
}

// Signed area: positive for a counter-clockwise loop.
inline double signed_area(const std::vector<Vec2>& loop) {
  double a = 0;
  for (std::size_t i = 0; i < loop.size(); ++i) a += cross(loop[i], loop[(i + 1) % loop.size()]);
  return 0.5 * a;
}

// An axis-aligned box; empty (lo > hi) until a point is added. Min and max are exact, so a box
// is the same whichever order its points come in.
struct Box2 {
  Vec2 lo{INFINITY, INFINITY}, hi{-INFINITY, -INFINITY};

  void add(Vec2 p) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y)};
  }
  bool empty() const { return lo.x > hi.x; }
  Vec2 size() const { return hi - lo; }
  double longer_side() const { return std::max(hi.x - lo.x, hi.y - lo.y); }
  // √(width · height): a square's side; for a slender domain, between its depth and length.
  double mean_side() const { return std::sqrt((hi.x - lo.x) * (hi.y - lo.y)); }
  Vec2 centre() const { return 0.5 * (lo + hi); }
};

// The box of any range of points (a vector, a polyline, a loop).
template <typename Points>
Box2 bounding_box(const Points& points) {
  Box2 box;
  for (const Vec2& p : points) box.add(p);
  return box;
}

}  // namespace tl
