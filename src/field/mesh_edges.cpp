#include "field/mesh_edges.h"

#include <algorithm>
#include <cstddef>

namespace tl {

std::vector<std::array<uint32_t, 2>> mesh_edges(const TriMesh2& mesh) {
  const std::size_t n = mesh.points.size();
  const auto each_side = [&](auto&& f) {
    for (const auto& t : mesh.triangles)
      for (int c = 0; c < 3; ++c) f(std::min(t[c], t[(c + 1) % 3]), std::max(t[c], t[(c + 1) % 3]));
  };
  std::vector<std::size_t> start(n + 1, 0);
  each_side([&](uint32_t a, uint32_t) { ++start[a + 1]; });
  for (std::size_t v = 0; v < n; ++v) start[v + 1] += start[v];
  std::vector<uint32_t> higher(start[n]);
  std::vector<std::size_t> fill(start.begin(), start.end() - 1);
  each_side([&](uint32_t a, uint32_t b) { higher[fill[a]++] = b; });
  std::vector<std::array<uint32_t, 2>> edges;
  edges.reserve(start[n] / 2 + n);
  for (std::size_t a = 0; a < n; ++a) {
    const auto first = higher.begin() + static_cast<std::ptrdiff_t>(start[a]);
    const auto last = higher.begin() + static_cast<std::ptrdiff_t>(start[a + 1]);
    std::sort(first, last);
    for (auto b = first; b != last; ++b)
      if (b == first || *b != *(b - 1)) edges.push_back({static_cast<uint32_t>(a), *b});
  }
  return edges;
}

}  // namespace tl
