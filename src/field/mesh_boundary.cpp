#include "field/mesh_boundary.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "field/geometry2.h"

namespace tl {
namespace {

// The triangles' directed sides (tail → head) bucketed by tail, each bucket sorted by head and
// without repeats: a counting sort, linear in the mesh (a map of every side was a tenth of a
// 513² field's segmentation). head[start[v] .. end[v]) are v's heads.
struct DirectedSides {
  std::vector<uint32_t> start, end, head;
  bool has(uint32_t a, uint32_t b) const {
    return std::find(head.begin() + start[a], head.begin() + end[a], b) != head.begin() + end[a];
  }
};

DirectedSides directed_sides(const TriMesh2& mesh) {
  const std::size_t n = mesh.points.size();
  DirectedSides s;
  s.start.assign(n + 1, 0);
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) ++s.start[t[k] + 1];
  for (std::size_t v = 0; v < n; ++v) s.start[v + 1] += s.start[v];
  s.head.resize(s.start[n]);
  std::vector<uint32_t> fill(s.start.begin(), s.start.end() - 1);
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) s.head[fill[t[k]]++] = t[(k + 1) % 3];
  s.end.resize(n);
  for (std::size_t v = 0; v < n; ++v) {
    const auto first = s.head.begin() + s.start[v], last = s.head.begin() + s.start[v + 1];
    std::sort(first, last);  // a handful of sides
    s.end[v] = static_cast<uint32_t>(std::unique(first, last) - s.head.begin());
  }
  return s;
}

std::vector<Vec2> loop_positions(const TriMesh2& mesh, const BoundaryLoop& loop) {
  std::vector<Vec2> points;
  points.reserve(loop.vertices.size());
  for (uint32_t v : loop.vertices) points.push_back(mesh.points[v]);
  return points;
}

}  // namespace

std::vector<BoundaryLoop> boundary_loops(const TriMesh2& mesh) {
  // Boundary sides (those without an opposite), in (tail, head) order: side[from[a] ..
  // from[a + 1]) leave a.
  const std::size_t n = mesh.points.size();
  const DirectedSides sides = directed_sides(mesh);
  std::vector<std::pair<uint32_t, uint32_t>> side;
  std::vector<uint32_t> from(n + 1, 0);
  for (uint32_t a = 0; a < n; ++a) {
    from[a] = static_cast<uint32_t>(side.size());
    for (uint32_t k = sides.start[a]; k < sides.end[a]; ++k)
      if (!sides.has(sides.head[k], a)) side.emplace_back(a, sides.head[k]);
  }
  from[n] = static_cast<uint32_t>(side.size());

  // Each loop starts at the lowest unused side and follows unused sides head to tail.
  std::vector<BoundaryLoop> loops;
  std::vector<char> used(side.size(), 0);
  for (std::size_t first = 0;; ++first) {
    while (first < side.size() && used[first]) ++first;
    if (first == side.size()) break;
    const uint32_t start = side[first].first;
    BoundaryLoop loop;
    uint32_t prev = start, cur = side[first].second;
    used[first] = 1;
    loop.vertices.push_back(start);
    while (cur != start) {
      loop.vertices.push_back(cur);
      std::size_t pick = side.size();
      int open = 0;
      for (std::size_t k = from[cur]; k < from[cur + 1]; ++k)
        if (!used[k]) pick = open++ == 0 ? k : pick;
      if (open == 0) break;  // open chain: cannot happen on a valid mesh
      if (open > 1) {
        // Pinched vertex: take the side turning most to the right of the incoming one.
        const Vec2 in = mesh.points[cur] - mesh.points[prev];
        double best = 1e300;
        for (std::size_t k = from[cur]; k < from[cur + 1]; ++k) {
          if (used[k]) continue;
          const Vec2 out = mesh.points[side[k].second] - mesh.points[cur];
          const double angle = std::atan2(cross(in, out), dot(in, out));
          if (angle < best) best = angle, pick = k;
        }
      }
      prev = cur;
      cur = side[pick].second;
      used[pick] = 1;
    }
    loop.outer = signed_area(loop_positions(mesh, loop)) > 0;
    loops.push_back(std::move(loop));
  }
  return loops;
}

}  // namespace tl
