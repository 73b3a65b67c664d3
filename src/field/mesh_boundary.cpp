#include "field/mesh_boundary.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace tl {

std::vector<BoundaryLoop> boundary_loops(const TriMesh2& mesh) {
  // Directed edges; a boundary edge has no opposite.
  std::map<std::pair<uint32_t, uint32_t>, int> directed;
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) directed[{t[k], t[(k + 1) % 3]}] += 1;
  std::multimap<uint32_t, uint32_t> next;  // boundary edge a → b
  for (const auto& [e, count] : directed)
    if (!directed.count({e.second, e.first})) next.emplace(e.first, e.second);

  std::vector<BoundaryLoop> loops;
  while (!next.empty()) {
    const uint32_t start = next.begin()->first;
    BoundaryLoop loop;
    uint32_t prev = start, cur = next.begin()->second;
    next.erase(next.begin());
    loop.vertices.push_back(start);
    while (cur != start) {
      loop.vertices.push_back(cur);
      auto [lo, hi] = next.equal_range(cur);
      if (lo == hi) break;  // open chain: cannot happen on a valid mesh
      auto pick = lo;
      if (std::next(lo) != hi) {
        // Pinched vertex: take the edge turning most to the right of the incoming one.
        const Vec2 in = mesh.points[cur] - mesh.points[prev];
        double best = 1e300;
        for (auto it = lo; it != hi; ++it) {
          const Vec2 out = mesh.points[it->second] - mesh.points[cur];
          const double angle = std::atan2(cross(in, out), dot(in, out));
          if (angle < best) best = angle, pick = it;
        }
      }
      prev = cur;
      cur = pick->second;
      next.erase(pick);
    }
    double area2 = 0;
    for (std::size_t i = 0; i < loop.vertices.size(); ++i)
      area2 += cross(mesh.points[loop.vertices[i]],
                     mesh.points[loop.vertices[(i + 1) % loop.vertices.size()]]);
    loop.outer = area2 > 0;
    loops.push_back(std::move(loop));
  }
  return loops;
}

}  // namespace tl
