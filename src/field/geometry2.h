// geometry2.h — the one home of elementary planar geometry shared by the stages: even-odd
// point-in-polygon over several loops (an outer boundary and its holes), closest points and
// distances to segments and polylines, signed area.
//
//   closest_point_on_segment({0, 1}, {-1, 0}, {1, 0})  == Vec2{0, 0}
//   distance_to_segment({0, 1}, {-1, 0}, {1, 0})       == 1
//   signed_area({{0, 0}, {1, 0}, {0, 1}})               == 0.5 (counter-clockwise)
#pragma once

#include <algorithm>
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

}  // namespace tl
