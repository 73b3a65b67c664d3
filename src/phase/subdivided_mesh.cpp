#include "phase/subdivided_mesh.h"

#include <algorithm>
#include <cmath>

#include "core/check.h"
#include "field/mesh_edges.h"

namespace tl {
namespace {

uint64_t edge_key(uint32_t a, uint32_t b) {
  return (static_cast<uint64_t>(std::min(a, b)) << 32) | std::max(a, b);
}

// The field's edges, each once, sorted by edge_key (mesh_edges' order): edge e's k − 1 inner
// vertices are numbered from V + e·(k − 1), running from its smaller vertex to its larger.
std::vector<uint64_t> sorted_edges(const TriMesh2& mesh) {
  const std::vector<std::array<uint32_t, 2>> edges = mesh_edges(mesh);
  std::vector<uint64_t> keys(edges.size());
  for (std::size_t e = 0; e < edges.size(); ++e) keys[e] = edge_key(edges[e][0], edges[e][1]);
  return keys;
}

// The refined vertex numbers of one field triangle's lattice points, and their barycentric
// coordinates in it.
struct TriangleLattice {
  int k = 1;
  std::vector<uint32_t> vertex;  // (i, j) at j·(k + 1) + i

  uint32_t at(int i, int j) const { return vertex[static_cast<std::size_t>(j * (k + 1) + i)]; }
};

// The vertex of lattice point `s` of k along the field edge a → b.
uint32_t edge_vertex(const std::vector<uint64_t>& edges, std::size_t first_edge_vertex, int k,
                     uint32_t a, uint32_t b, int s) {
  const auto e = static_cast<std::size_t>(
      std::lower_bound(edges.begin(), edges.end(), edge_key(a, b)) - edges.begin());
  const int along = a < b ? s : k - s;  // counted from the smaller vertex
  return static_cast<uint32_t>(first_edge_vertex + e * static_cast<std::size_t>(k - 1) +
                               static_cast<std::size_t>(along - 1));
}

TriangleLattice lattice_of(const std::array<uint32_t, 3>& t, int k,
                           const std::vector<uint64_t>& edges, std::size_t first_edge_vertex,
                           std::size_t first_inner_vertex) {
  TriangleLattice l;
  l.k = k;
  l.vertex.assign(static_cast<std::size_t>((k + 1) * (k + 1)), 0);
  uint32_t inner = static_cast<uint32_t>(first_inner_vertex);
  for (int j = 0; j <= k; ++j)
    for (int i = 0; i + j <= k; ++i) {
      uint32_t& v = l.vertex[static_cast<std::size_t>(j * (k + 1) + i)];
      if (i == 0 && j == 0)
        v = t[0];
      else if (i == k)
        v = t[1];
      else if (j == k)
        v = t[2];
      else if (j == 0)
        v = edge_vertex(edges, first_edge_vertex, k, t[0], t[1], i);
      else if (i == 0)
        v = edge_vertex(edges, first_edge_vertex, k, t[0], t[2], j);
      else if (i + j == k)
        v = edge_vertex(edges, first_edge_vertex, k, t[1], t[2], j);
      else
        v = inner++;
    }
  return l;
}

}  // namespace

std::size_t subdivided_vertex_count(const TriMesh2& mesh, int k) {
  if (k <= 1) return mesh.points.size();
  const std::size_t kk = static_cast<std::size_t>(k);
  return mesh.points.size() + sorted_edges(mesh).size() * (kk - 1) +
         mesh.triangles.size() * (kk - 1) * (kk - 2) / 2;
}

SubdividedField subdivide_field(const TensorField2& field, int k,
                                const std::vector<double>& values) {
  TL_CHECK(k >= 1 && k <= kMaxSubdivision, "a subdivision of 1 to 64 segments per edge");
  TL_CHECK(values.empty() || values.size() == field.mesh.points.size(),
           "one value per vertex of the field, or none");
  const TriMesh2& mesh = field.mesh;
  const std::vector<uint64_t> edges = sorted_edges(mesh);
  const std::size_t kk = static_cast<std::size_t>(k);
  const std::size_t first_edge_vertex = mesh.points.size();
  const std::size_t first_inner = first_edge_vertex + edges.size() * (kk - 1);
  const std::size_t vertices = first_inner + mesh.triangles.size() * (kk - 1) * (kk - 2) / 2;
  SubdividedField out;
  TriMesh2& m = out.field.mesh;
  m.points.resize(vertices);
  out.field.tensors.resize(vertices);
  if (!values.empty()) out.values.resize(vertices);
  m.triangles.resize(mesh.triangles.size() * kk * kk);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    const TriangleLattice l =
        lattice_of(tri, k, edges, first_edge_vertex, first_inner + t * (kk - 1) * (kk - 2) / 2);
    // Every lattice point's position, tensor and value (edge points are written by both
    // triangles beside the edge: the same numbers, from the edge's two ends).
    for (int j = 0; j <= k; ++j)
      for (int i = 0; i + j <= k; ++i) {
        const uint32_t v = l.at(i, j);
        if (v < mesh.points.size()) {
          m.points[v] = mesh.points[v], out.field.tensors[v] = field.tensors[v];
          if (!values.empty()) out.values[v] = values[v];
          continue;
        }
        // The non-zero weights in the order of the field's vertex numbers, so that a point of
        // an edge gets the same bits from both triangles beside it.
        std::array<std::pair<uint32_t, double>, 3> w = {
            {{tri[0], static_cast<double>(k - i - j) / k},
             {tri[1], static_cast<double>(i) / k},
             {tri[2], static_cast<double>(j) / k}}};
        std::sort(w.begin(), w.end());
        Vec2 p{0, 0};
        SymTensor2 s{0, 0, 0};
        double value = 0;
        for (const auto& [c, b] : w) {
          if (b == 0) continue;
          p = p + b * mesh.points[c];
          const SymTensor2& a = field.tensors[c];
          s.xx += b * a.xx, s.xy += b * a.xy, s.yy += b * a.yy;
          if (!values.empty()) value += b * values[c];
        }
        m.points[v] = p, out.field.tensors[v] = s;
        if (!values.empty()) out.values[v] = value;
      }
    std::array<uint32_t, 3>* sub = &m.triangles[t * kk * kk];
    std::size_t up = 0, down = kk * (kk + 1) / 2;
    for (int j = 0; j < k; ++j)
      for (int i = 0; i + j < k; ++i) {
        sub[up++] = {l.at(i, j), l.at(i + 1, j), l.at(i, j + 1)};
        if (i + j < k - 1) sub[down++] = {l.at(i + 1, j), l.at(i + 1, j + 1), l.at(i, j + 1)};
      }
  }
  return out;
}

}  // namespace tl
