#include "field/mesh_repair.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <unordered_map>

namespace tl {
namespace {

double mean_edge_length(const TriMesh2& mesh) {
  double sum = 0;
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k) sum += length(mesh.points[t[k]] - mesh.points[t[(k + 1) % 3]]);
  return mesh.triangles.empty() ? 0 : sum / (3.0 * static_cast<double>(mesh.triangles.size()));
}

double tensor_difference(const SymTensor2& a, const SymTensor2& b) {
  return std::max({std::abs(a.xx - b.xx), std::abs(a.xy - b.xy), std::abs(a.yy - b.yy)});
}

// Points closer than `tol`, each to the lowest index among them: sorted by x, each compared
// with the next ones within tol in x.
std::vector<uint32_t> weld_map(const std::vector<Vec2>& p, double tol) {
  std::vector<uint32_t> order(p.size());
  std::iota(order.begin(), order.end(), 0u);
  std::sort(order.begin(), order.end(),
            [&](uint32_t a, uint32_t b) { return p[a].x < p[b].x || (p[a].x == p[b].x && a < b); });
  std::vector<uint32_t> same(p.size());
  std::iota(same.begin(), same.end(), 0u);
  for (std::size_t i = 0; i < order.size(); ++i) {
    for (std::size_t j = i + 1; j < order.size() && p[order[j]].x - p[order[i]].x <= tol; ++j) {
      const uint32_t a = std::min(order[i], order[j]), b = std::max(order[i], order[j]);
      if (same[a] != a || same[b] != b || length(p[b] - p[a]) > tol) continue;
      same[b] = a;
    }
  }
  return same;
}

void weld_points(TensorField2& field, double tol, MeshRepairs& repairs) {
  const std::vector<uint32_t> same = weld_map(field.mesh.points, tol);
  double largest = 0, jump = 0;
  for (const SymTensor2& t : field.tensors)
    largest = std::max({largest, std::abs(t.xx), std::abs(t.xy), std::abs(t.yy)});
  for (std::size_t b = 0; b < same.size(); ++b) {
    if (same[b] == b) continue;
    ++repairs.welded_points;
    jump = std::max(jump, tensor_difference(field.tensors[same[b]], field.tensors[b]));
  }
  for (auto& t : field.mesh.triangles)
    for (uint32_t& v : t) v = same[v];
  repairs.welded_tensor_difference = largest > 0 ? jump / largest : 0;
}

uint64_t edge_key(uint32_t a, uint32_t b) {
  return (uint64_t{std::min(a, b)} << 32) | std::max(a, b);
}

// The slivers' removal: triangles marked dead, the neighbours across long sides split.
class SliverRemover {
 public:
  SliverRemover(TriMesh2& mesh, double min_height) : mesh_(mesh), min_height_(min_height) {
    for (std::size_t t = 0; t < mesh_.triangles.size(); ++t) add_edges(t);
    dead_.assign(mesh_.triangles.size(), false);
  }

  void run(MeshRepairs& repairs) {
    // Triangles appended by splits are visited too (a split can leave a new sliver); each
    // split halves a side, so this ends — the bound only guards against a pathological mesh
    // (what is left is then refused by validation as zero-area).
    const std::size_t bound = 4 * mesh_.triangles.size() + 16;
    for (std::size_t t = 0; t < mesh_.triangles.size() && t < bound; ++t) {
      if (dead_[t]) continue;
      const auto tri = mesh_.triangles[t];
      int long_side = -1;
      if (!is_sliver(tri, long_side)) continue;
      const uint32_t a = tri[long_side], b = tri[(long_side + 1) % 3], m = tri[(long_side + 2) % 3];
      kill(t);
      ++repairs.removed_slivers;
      const std::size_t other = neighbour(a, b);
      if (other == kNone) continue;  // the long side is on the boundary
      split(other, a, b, m);
      ++repairs.split_triangles;
    }
    std::size_t kept = 0;
    for (std::size_t t = 0; t < mesh_.triangles.size(); ++t)
      if (!dead_[t]) mesh_.triangles[kept++] = mesh_.triangles[t];
    mesh_.triangles.resize(kept);
  }

 private:
  static constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  TriMesh2& mesh_;
  double min_height_;
  std::unordered_map<uint64_t, std::vector<std::size_t>> edges_;
  std::vector<bool> dead_;

  void add_edges(std::size_t t) {
    const auto& tri = mesh_.triangles[t];
    for (int k = 0; k < 3; ++k) edges_[edge_key(tri[k], tri[(k + 1) % 3])].push_back(t);
  }
  void kill(std::size_t t) {
    dead_[t] = true;
    const auto& tri = mesh_.triangles[t];
    for (int k = 0; k < 3; ++k) {
      auto& list = edges_[edge_key(tri[k], tri[(k + 1) % 3])];
      list.erase(std::remove(list.begin(), list.end(), t), list.end());
    }
  }
  std::size_t neighbour(uint32_t a, uint32_t b) const {
    const auto it = edges_.find(edge_key(a, b));
    return it == edges_.end() || it->second.empty() ? kNone : it->second.front();
  }
  // Height over the longest side below the threshold; `long_side` is the side's first corner.
  bool is_sliver(const std::array<uint32_t, 3>& tri, int& long_side) const {
    double longest = 0;
    for (int k = 0; k < 3; ++k) {
      const double l = length(mesh_.points[tri[(k + 1) % 3]] - mesh_.points[tri[k]]);
      if (l > longest) longest = l, long_side = k;
    }
    const Vec2 a = mesh_.points[tri[0]], b = mesh_.points[tri[1]], c = mesh_.points[tri[2]];
    return longest > 0 && std::abs(cross(b - a, c - a)) / longest <= min_height_;
  }
  // Triangle t has the side a–b (either way round); it becomes two triangles through m.
  void split(std::size_t t, uint32_t a, uint32_t b, uint32_t m) {
    auto tri = mesh_.triangles[t];
    int k = 0;
    while (!((tri[k] == a && tri[(k + 1) % 3] == b) || (tri[k] == b && tri[(k + 1) % 3] == a))) ++k;
    const uint32_t first = tri[k], second = tri[(k + 1) % 3], apex = tri[(k + 2) % 3];
    kill(t);
    for (const std::array<uint32_t, 3> half : {std::array{first, m, apex}, {m, second, apex}}) {
      mesh_.triangles.push_back(half);
      dead_.push_back(false);
      add_edges(mesh_.triangles.size() - 1);
    }
  }
};

}  // namespace

std::vector<uint32_t> coincident_points(const TriMesh2& mesh) {
  return weld_map(mesh.points, 1e-6 * mean_edge_length(mesh));
}

MeshRepairs repair_mesh(TensorField2& field) {
  MeshRepairs repairs;
  const double h = mean_edge_length(field.mesh);
  if (h == 0) return repairs;
  weld_points(field, 1e-6 * h, repairs);
  auto& tris = field.mesh.triangles;
  const auto first_degenerate = std::remove_if(tris.begin(), tris.end(), [](const auto& t) {
    return t[0] == t[1] || t[1] == t[2] || t[0] == t[2];
  });
  repairs.dropped_degenerate = static_cast<std::size_t>(tris.end() - first_degenerate);
  tris.erase(first_degenerate, tris.end());
  SliverRemover(field.mesh, 1e-7 * h).run(repairs);
  return repairs;
}

}  // namespace tl
