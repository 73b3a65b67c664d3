#include "phase/stripe_phase.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <Eigen/Sparse>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numbers>
#include <string>

#include "core/check.h"
#include "field/eigen2.h"
#include "field/mesh_edges.h"
#include "field/mesh_metrics.h"
#include "phase/subdivided_mesh.h"

namespace tl {
namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

// x into (−π, π].
double wrap(double x) {
  return x - kTwoPi * std::ceil((x - std::numbers::pi) / kTwoPi);
}

// f(k) for k in [0, n) in parallel: for loops whose every k writes only its own element (the
// same bits on any thread count).
template <typename F>
void for_each_in_parallel(std::size_t n, const F& f) {
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 4096), [&](const auto& range) {
    for (std::size_t k = range.begin(); k != range.end(); ++k) f(k);
  });
}

struct Edge {
  uint32_t i = 0, j = 0;  // i < j
  int sign = 1;           // s_ij = sign⟨X_i, X_j⟩
  double omega = 0;       // ω_ij, in X_i's orientation
  double delta = 0;       // ω̃_ij: the phase difference i → j in X_i's orientation
};

// What only the energy of step 2 needs of each edge, dropped once the mesh's level is built (a
// large solve's peak memory is the mesh's level beside its first coarsening).
struct EdgeTerms {
  std::vector<double> weight;  // cotangent weight from the non-branch triangles beside it
  std::vector<double> cos_omega, sin_omega;
};

// The edges of the mesh, sorted by (i, j) (field/mesh_edges.h), and per triangle the index of
// the edge opposite each corner (so the result does not depend on hash order): found among the
// few edges whose smaller vertex is the side's.
void collect_edges(const TriMesh2& mesh, std::vector<Edge>& edges,
                   std::vector<std::array<uint32_t, 3>>& triangle_edges) {
  const std::vector<std::array<uint32_t, 2>> pairs = mesh_edges(mesh);
  edges.resize(pairs.size());
  std::vector<uint32_t> first(mesh.points.size() + 1, 0);  // edges from v: first[v] ..
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    edges[k] = {pairs[k][0], pairs[k][1]};
    ++first[pairs[k][0] + 1];
  }
  for (std::size_t v = 0; v + 1 < first.size(); ++v) first[v + 1] += first[v];
  triangle_edges.resize(mesh.triangles.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t)
    for (int c = 0; c < 3; ++c) {
      const uint32_t a = mesh.triangles[t][(c + 1) % 3], b = mesh.triangles[t][(c + 2) % 3];
      const uint32_t lo = std::min(a, b), hi = std::max(a, b);
      uint32_t k = first[lo];
      while (pairs[k][1] != hi) ++k;  // the side is one of lo's edges
      triangle_edges[t][static_cast<std::size_t>(c)] = k;
    }
}

constexpr uint32_t kNoEdge = UINT32_MAX;

// Compressed rows of pairs by vertex: the indices of the pairs (edges, links) that have v as
// an end are item[start[v] .. start[v + 1]), in pair order.
struct VertexRows {
  std::vector<uint32_t> start, item;
};

template <typename Pair>
VertexRows rows_by_vertex(std::size_t n, const std::vector<Pair>& pairs) {
  VertexRows rows;
  rows.start.assign(n + 1, 0);
  rows.item.resize(2 * pairs.size());
  for (const Pair& e : pairs) ++rows.start[e.i + 1], ++rows.start[e.j + 1];
  for (std::size_t v = 0; v < n; ++v) rows.start[v + 1] += rows.start[v];
  std::vector<uint32_t> fill(rows.start.begin(), rows.start.end() - 1);
  for (uint32_t k = 0; k < pairs.size(); ++k)
    rows.item[fill[pairs[k].i]++] = k, rows.item[fill[pairs[k].j]++] = k;
  return rows;
}

// The vertices in breadth-first order over the edges (from the lowest index of each connected
// piece) and the edge each was reached by; x is flipped so that every vertex agrees with the
// one it was reached from (step 0 of the header).
struct OrientationTree {
  std::vector<uint32_t> order, parent_edge;
};

OrientationTree orient_along_tree(std::size_t n, const std::vector<Edge>& edges,
                                  std::vector<Vec2>& x) {
  const VertexRows rows = rows_by_vertex(n, edges);
  const std::vector<uint32_t>&start = rows.start, &adjacent = rows.item;
  OrientationTree tree;
  tree.parent_edge.assign(n, kNoEdge);
  tree.order.reserve(n);
  std::vector<bool> seen(n, false);
  for (uint32_t root = 0; root < n; ++root) {
    if (seen[root]) continue;
    seen[root] = true;
    std::size_t head = tree.order.size();
    tree.order.push_back(root);
    while (head < tree.order.size()) {
      const uint32_t v = tree.order[head++];
      for (uint32_t k = start[v]; k < start[v + 1]; ++k) {
        const Edge& e = edges[adjacent[k]];
        const uint32_t w = e.i == v ? e.j : e.i;
        if (seen[w]) continue;
        seen[w] = true;
        if (dot(x[w], x[v]) < 0) x[w] = -1.0 * x[w];
        tree.parent_edge[w] = adjacent[k];
        tree.order.push_back(w);
      }
    }
  }
  return tree;
}

// The 2 × 2 real map that carries ψ at `from` to ψ at the other end of `e` with no energy on
// the edge: the term |M ψ_j − R(ω) ψ_i|² vanishes for ψ_j = M R(ω) ψ_i (M = diag(1, s) is its
// own inverse), and ψ_i = (M R(ω))ᵀ ψ_j.
struct Map2 {
  double m[2][2];
  Map2 operator*(const Map2& o) const {
    Map2 r{};
    for (int a = 0; a < 2; ++a)
      for (int b = 0; b < 2; ++b) r.m[a][b] = m[a][0] * o.m[0][b] + m[a][1] * o.m[1][b];
    return r;
  }
};
constexpr Map2 kIdentity2{{{1, 0}, {0, 1}}};

Map2 transposed(const Map2& t) {
  return {{{t.m[0][0], t.m[1][0]}, {t.m[0][1], t.m[1][1]}}};
}

// Of edge k (`e`), from its end i.
Map2 transport(const Edge& e, const EdgeTerms& terms, std::size_t k) {
  const double c = terms.cos_omega[k], s = terms.sin_omega[k];
  return {{{c, -s}, {e.sign * s, e.sign * c}}};
}

// The phase difference a → b along `e` in the orientation of X_a.
double difference(const Edge& e, uint32_t a) {
  return a == e.i ? e.delta : -e.sign * e.delta;
}

}  // namespace

double stripe_phase_period(const TriMesh2& mesh, double wanted, int subdivision) {
  return stripe_phase_period(mean_edge_length(mesh), wanted, subdivision);
}

double stripe_phase_period(double mean_edge, double wanted, int subdivision) {
  const double limit = 4 * mean_edge / subdivision;
  if (!(wanted > 0) || limit <= wanted) return wanted;
  double period = wanted;
  while (1.1 * period < limit) period *= 2;
  return std::max(period, limit);
}

int stripe_phase_subdivision(const TriMesh2& mesh, double wanted, std::size_t max_vertices) {
  return stripe_phase_subdivision(mesh, mean_edge_length(mesh), wanted, max_vertices);
}

int stripe_phase_subdivision(const TriMesh2& mesh, double mean_edge, double wanted,
                             std::size_t max_vertices) {
  if (!(wanted > 0) || mesh.triangles.empty()) return 1;
  const double ratio = 4 * mean_edge / (1.1 * wanted);
  int k = std::clamp(static_cast<int>(std::ceil(ratio)), 1, kMaxSubdivision);
  if (k == 1) return 1;  // the field's mesh carries it: no edges to count
  const auto v = static_cast<double>(mesh.points.size());
  const auto e = static_cast<double>(subdivided_vertex_count(mesh, 2)) - v;  // one per edge
  const auto t = static_cast<double>(mesh.triangles.size());
  const auto count = [&](double s) { return v + e * (s - 1) + t * (s - 1) * (s - 2) / 2; };
  while (k > 1 && count(k) > static_cast<double>(max_vertices)) --k;
  return k;
}

// The energy and the mass of step 2 on one level of unknowns (the mesh's vertices, or
// aggregates of them), kept as links rather than matrices so that coarser levels are cheap:
//   E(ψ) = Σ_links [W (|ψ_i|² + |ψ_j|²) − 2 ψ_jᵀ G ψ_i] + Σ_v ψ_vᵀ S_v ψ_v,  M(ψ) = Σ_v m_v |ψ_v|²
// On the mesh a link is an edge: W = w_ij, G = w_ij·M R(ω_ij) (so the term is w|ψ_j − MRψ_i|²)
// and S = 0.
struct Link {
  uint32_t i = 0, j = 0;  // i < j
  double weight = 0;      // W
  Map2 map{};             // G, carrying ψ_i towards ψ_j
};

struct Level {
  std::size_t n = 0;
  std::vector<Link> links;  // sorted by (i, j)
  std::vector<double> mass;
  std::vector<std::array<double, 3>> self;  // S_v as (xx, xy, yy); empty: all zero (the mesh)
  std::vector<uint32_t> start, link;        // the links at v: link[start[v] .. start[v + 1])
};

constexpr std::array<double, 3> kNoSelf{0, 0, 0};  // a vertex's S on the mesh's own level

void index_links(Level& level) {
  VertexRows rows = rows_by_vertex(level.n, level.links);
  level.start = std::move(rows.start);
  level.link = std::move(rows.item);
}

// G of link l as seen from `from`: what it carries ψ_from with towards the other end.
Map2 map_from(const Link& l, uint32_t from) {
  return from == l.i ? l.map : transposed(l.map);
}

// The nearest rotation or reflection to t (its polar factor).
Map2 nearest_orthogonal(const Map2& t) {
  const double a = t.m[0][0], b = t.m[0][1], c = t.m[1][0], d = t.m[1][1];
  if (a * d - b * c >= 0) {
    const double p = a + d, q = c - b, r = std::sqrt(p * p + q * q);
    return r > 0 ? Map2{{{p / r, -q / r}, {q / r, p / r}}} : kIdentity2;
  }
  const double p = a - d, q = b + c, r = std::sqrt(p * p + q * q);
  return r > 0 ? Map2{{{p / r, q / r}, {q / r, -p / r}}} : kIdentity2;
}

// The level's matrices, for the direct solve (A is 2n × 2n, B its lumped mass).
void assemble(const Level& level, Eigen::SparseMatrix<double>& A, Eigen::SparseMatrix<double>& B) {
  std::vector<Eigen::Triplet<double>> a, b;
  a.reserve(8 * level.links.size() + 4 * level.n);
  std::vector<double> diagonal(level.n, 0.0);
  for (const Link& l : level.links) {
    diagonal[l.i] += l.weight, diagonal[l.j] += l.weight;
    const int i2 = static_cast<int>(2 * l.i), j2 = static_cast<int>(2 * l.j);
    for (int k = 0; k < 2; ++k)
      for (int c = 0; c < 2; ++c) {
        a.emplace_back(j2 + k, i2 + c, -l.map.m[k][c]);
        a.emplace_back(i2 + c, j2 + k, -l.map.m[k][c]);
      }
  }
  for (std::size_t v = 0; v < level.n; ++v) {
    const int d = static_cast<int>(2 * v);
    const auto& s = level.self.empty() ? kNoSelf : level.self[v];
    a.emplace_back(d, d, diagonal[v] + s[0]);
    a.emplace_back(d + 1, d + 1, diagonal[v] + s[2]);
    if (s[1] != 0) a.emplace_back(d, d + 1, s[1]), a.emplace_back(d + 1, d, s[1]);
    b.emplace_back(d, d, level.mass[v]);
    b.emplace_back(d + 1, d + 1, level.mass[v]);
  }
  const auto size = static_cast<Eigen::Index>(2 * level.n);
  A.resize(size, size), B.resize(size, size);
  A.setFromTriplets(a.begin(), a.end());
  B.setFromTriplets(b.begin(), b.end());
}

// Steps 2a and 2b of the header on one level: one sparse factor of K = A + σB.
Eigen::VectorXd direct_minimiser(const Level& level, double sigma,
                                 const StripePhaseParams& params) {
  Eigen::SparseMatrix<double> A, B;
  assemble(level, A, B);
  // One factor of K = A + σB serves both steps (σ = ν²/1000: small against the energy of a
  // phase off by a radian per period, large enough that K is well conditioned).
  const std::size_t n = level.n;
  const auto size = A.rows();
  const Eigen::SparseMatrix<double> K = A + sigma * B;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(K);
  // K is positive definite for any mesh validation accepts (σB > 0 on every vertex with area).
  TL_CHECK_MSG(solver.info() == Eigen::Success, "the stripe phase system A + σB is factored",
               std::to_string(n) + " unknowns");
  // 2a. Inverse iteration towards the smallest eigenvector (from a fixed start: same bits).
  Eigen::VectorXd psi(size);
  for (Eigen::Index k = 0; k < size; ++k) psi[k] = std::cos(0.7 * static_cast<double>(k) + 0.3);
  for (int it = 0; it < params.iterations; ++it) {
    psi = solver.solve(B * psi);
    psi /= std::sqrt(psi.dot(B * psi));
  }
  // 2b. The eigenvector's magnitude gathers where the field is easy to follow and fades where it
  // is not, and there its phase drifts off the field. Relax towards |ψ_i| = 1 instead: scale
  // every vertex to magnitude 1, then one implicit smoothing step (K ψ' = σBψ, a step of
  // ∂ψ/∂τ = −(A/σB)ψ), repeated. Measured on the two-point load, 257², the period of four mean
  // edges (1/54 of the side), solved directly: 84.2 % of the anisotropic points within 10° of
  // the field with no relaxation, 96.1 % after 30 steps.
  for (int it = 0; it < params.relaxation; ++it) {
    for (std::size_t v = 0; v < n; ++v) {
      const auto re = static_cast<Eigen::Index>(2 * v), im = re + 1;
      const double r = std::hypot(psi[re], psi[im]);
      if (r > 0) psi[re] /= r, psi[im] /= r;
    }
    psi = solver.solve(sigma * (B * psi));
  }
  return psi;
}

// The next coarser level and the prolongation (per fine unknown its aggregate and the map C_v
// from the aggregate's value to its own). Aggregates: in index order, an unknown not yet taken
// and its free neighbours along links of positive weight, each member's map the link's nearest
// rotation or reflection from the root — so a wave of the target frequency is represented
// exactly. The coarse terms follow by substituting ψ_v = C_v z_a into E and M (a Galerkin
// restriction, term by term).
struct Prolongation {
  std::vector<uint32_t> aggregate;
  std::vector<Map2> map;
};

Level coarsen(const Level& fine, Prolongation& p) {
  const std::size_t n = fine.n;
  constexpr uint32_t kFree = UINT32_MAX;
  p.aggregate.assign(n, kFree);
  p.map.assign(n, kIdentity2);
  uint32_t m = 0;
  for (uint32_t v = 0; v < n; ++v) {
    if (p.aggregate[v] != kFree) continue;
    p.aggregate[v] = m;
    for (uint32_t k = fine.start[v]; k < fine.start[v + 1]; ++k) {
      const Link& l = fine.links[fine.link[k]];
      const uint32_t w = l.i == v ? l.j : l.i;
      if (p.aggregate[w] != kFree || l.weight <= 0) continue;
      p.aggregate[w] = m;
      p.map[w] = nearest_orthogonal(map_from(l, v));
    }
    ++m;
  }
  Level coarse;
  coarse.n = m;
  coarse.mass.assign(m, 0.0);
  coarse.self.assign(m, {0, 0, 0});
  for (std::size_t v = 0; v < n; ++v) {
    const uint32_t a = p.aggregate[v];
    coarse.mass[a] += fine.mass[v];
    const auto& s = fine.self.empty() ? kNoSelf : fine.self[v];
    if (s[0] != 0 || s[1] != 0 || s[2] != 0) {  // CᵀSC
      const Map2 c = p.map[v],
                 sc{{{s[0] * c.m[0][0] + s[1] * c.m[1][0], s[0] * c.m[0][1] + s[1] * c.m[1][1]},
                     {s[1] * c.m[0][0] + s[2] * c.m[1][0], s[1] * c.m[0][1] + s[2] * c.m[1][1]}}};
      const Map2 r = transposed(c) * sc;
      coarse.self[a][0] += r.m[0][0], coarse.self[a][1] += r.m[0][1],
          coarse.self[a][2] += r.m[1][1];
    }
  }
  std::vector<Link> terms;
  terms.reserve(fine.links.size());
  for (const Link& l : fine.links) {
    const uint32_t a = p.aggregate[l.i], b = p.aggregate[l.j];
    const Map2 g = transposed(p.map[l.j]) * l.map * p.map[l.i];  // z_a → z_b
    if (a == b) {
      // W(|z|² + |z|²) − 2 zᵀ g z = zᵀ (2W·I − g − gᵀ) z
      coarse.self[a][0] += 2 * l.weight - 2 * g.m[0][0];
      coarse.self[a][1] += -(g.m[0][1] + g.m[1][0]);
      coarse.self[a][2] += 2 * l.weight - 2 * g.m[1][1];
    } else if (a < b) {
      terms.push_back({a, b, l.weight, g});
    } else {
      terms.push_back({b, a, l.weight, transposed(g)});
    }
  }
  std::stable_sort(terms.begin(), terms.end(),
                   [](const Link& x, const Link& y) { return x.i != y.i ? x.i < y.i : x.j < y.j; });
  for (const Link& t : terms) {
    if (!coarse.links.empty() && coarse.links.back().i == t.i && coarse.links.back().j == t.j) {
      Link& l = coarse.links.back();
      l.weight += t.weight;
      for (int r = 0; r < 2; ++r)
        for (int c = 0; c < 2; ++c) l.map.m[r][c] += t.map.m[r][c];
    } else {
      coarse.links.push_back(t);
    }
  }
  index_links(coarse);
  return coarse;
}

// One unknown's step of a smoothing sweep: the mean of its own value and its neighbours'
// carried to it (weighted by the links), scaled to magnitude 1, from `psi` into `next`.
void sweep_unknown(const Level& level, const Eigen::VectorXd& psi, Eigen::VectorXd& next,
                   std::size_t v) {
  const auto re = static_cast<Eigen::Index>(2 * v);
  double acc[2] = {0, 0}, total = 0;
  for (uint32_t k = level.start[v]; k < level.start[v + 1]; ++k) {
    const Link& l = level.links[level.link[k]];
    if (l.weight <= 0) continue;
    const uint32_t u = l.i == v ? l.j : l.i;
    const Map2 t = map_from(l, u);
    const auto ur = static_cast<Eigen::Index>(2 * u);
    acc[0] += t.m[0][0] * psi[ur] + t.m[0][1] * psi[ur + 1];
    acc[1] += t.m[1][0] * psi[ur] + t.m[1][1] * psi[ur + 1];
    total += l.weight;
  }
  const double r0 = std::sqrt(psi[re] * psi[re] + psi[re + 1] * psi[re + 1]);
  if (r0 > 0) acc[0] += total * psi[re] / r0, acc[1] += total * psi[re + 1] / r0;
  const double r = std::sqrt(acc[0] * acc[0] + acc[1] * acc[1]);
  next[re] = r > 0 ? acc[0] / r : psi[re];
  next[re + 1] = r > 0 ? acc[1] / r : psi[re + 1];
}

// Damped Jacobi sweeps of the local minimiser under |ψ| = 1 (sweep_unknown). Each sweep reads
// only the last one's values, so its unknowns are updated in parallel with the same bits on any
// number of threads (smoothing is the largest share of a large phase's solve).
void smooth(const Level& level, Eigen::VectorXd& psi, int sweeps) {
  Eigen::VectorXd next(psi.size());
  for (int it = 0; it < sweeps; ++it) {
    for_each_in_parallel(level.n, [&](std::size_t v) { sweep_unknown(level, psi, next, v); });
    psi.swap(next);
  }
}

// Steps 2a and 2b on a level too large to factor quickly: solved on the next coarser level
// (recursively, until at most `direct_below` unknowns are left), prolonged, and smoothed here.
// The factor's cost grows faster than the mesh (19 s for the 513² grid, 313 s for 1025²); this
// path is linear but for the small direct solve at the bottom and gives the same alignment with
// the field (97.8 % against 97.7 % at 513²; tools/bench/phase_bench).
Eigen::VectorXd multilevel_minimiser(const Level& level, double sigma,
                                     const StripePhaseParams& params) {
  if (level.n <= params.direct_below) return direct_minimiser(level, sigma, params);
  Prolongation p;
  const Level coarse = coarsen(level, p);
  if (coarse.n * 10 > level.n * 9)  // aggregation stalled: solve here
    return direct_minimiser(level, sigma, params);
  const Eigen::VectorXd z = multilevel_minimiser(coarse, sigma, params);
  Eigen::VectorXd psi(static_cast<Eigen::Index>(2 * level.n));
  for (std::size_t v = 0; v < level.n; ++v) {
    const Map2& c = p.map[v];
    const auto a = static_cast<Eigen::Index>(2 * p.aggregate[v]);
    const auto r = static_cast<Eigen::Index>(2 * v);
    psi[r] = c.m[0][0] * z[a] + c.m[0][1] * z[a + 1];
    psi[r + 1] = c.m[1][0] * z[a] + c.m[1][1] * z[a + 1];
  }
  smooth(level, psi, params.sweeps);
  return psi;
}

// E(ψ) / M(ψ) on a level.
double rayleigh_quotient(const Level& level, const Eigen::VectorXd& psi) {
  double energy = 0, mass = 0;
  const auto at = [&](uint32_t v, int k) { return psi[static_cast<Eigen::Index>(2 * v + k)]; };
  for (const Link& l : level.links) {
    const double gi0 = l.map.m[0][0] * at(l.i, 0) + l.map.m[0][1] * at(l.i, 1);
    const double gi1 = l.map.m[1][0] * at(l.i, 0) + l.map.m[1][1] * at(l.i, 1);
    energy += l.weight * (at(l.i, 0) * at(l.i, 0) + at(l.i, 1) * at(l.i, 1) +
                          at(l.j, 0) * at(l.j, 0) + at(l.j, 1) * at(l.j, 1)) -
              2 * (at(l.j, 0) * gi0 + at(l.j, 1) * gi1);
  }
  for (uint32_t v = 0; v < level.n; ++v)
    mass += level.mass[v] * (at(v, 0) * at(v, 0) + at(v, 1) * at(v, 1));
  return mass > 0 ? energy / mass : 0;
}

// The contract of StripePhaseParams: the pipeline (stripe_phase_setup.h) and the benchmarks
// build them, never a user directly, so a value out of range is our bug, not the user's input.
void check_params(const TensorField2& field, const StripePhaseParams& params) {
  TL_CHECK_MSG(params.period > 0 && std::isfinite(params.period),
               "the stripe period is a positive length", "period " + std::to_string(params.period));
  TL_CHECK(params.iterations >= 1 && params.iterations <= 1000, "1 to 1000 inverse iterations");
  TL_CHECK(
      params.frequency_scale.empty() || params.frequency_scale.size() == field.mesh.points.size(),
      "one frequency scale per vertex of the field, or none");
  for (double f : params.frequency_scale)
    TL_CHECK_MSG(f > 0 && std::isfinite(f), "frequency scales are positive and finite",
                 "scale " + std::to_string(f));
  TL_CHECK(params.sweeps >= 0 && params.sweeps <= 1000, "0 to 1000 smoothing sweeps");
  TL_CHECK(params.relaxation >= 0 && params.relaxation <= 1000, "0 to 1000 relaxation steps");
  TL_CHECK(params.subdivision >= 1 && params.subdivision <= kMaxSubdivision,
           "a subdivision of 1 to 64 segments per edge");
}

namespace {

// The line field the phase grows along (step 0 of the header): across the stripes' own field.
std::vector<Vec2> growth_directions(const TensorField2& field, EigenField stripes) {
  std::vector<Vec2> x(field.tensors.size());
  for_each_in_parallel(x.size(), [&](std::size_t v) {
    const Eigen2 e = eigen_decompose(field.tensors[v]);
    x[v] = stripes == EigenField::kMajor ? e.minor : e.major;
  });
  return x;
}

// Step 1 of the header: s_ij and ω_ij per edge, for the oriented line field x; the terms'
// cos ω and sin ω (their weights follow, weigh_edges).
EdgeTerms edge_forms(const TriMesh2& mesh, const std::vector<Vec2>& x, double nu,
                     const std::vector<double>& frequency_scale, std::vector<Edge>& edges) {
  const auto scale = [&](uint32_t v) { return frequency_scale.empty() ? 1.0 : frequency_scale[v]; };
  EdgeTerms terms;
  terms.weight.assign(edges.size(), 0.0);
  terms.cos_omega.resize(edges.size()), terms.sin_omega.resize(edges.size());
  for_each_in_parallel(edges.size(), [&](std::size_t k) {  // each edge alone
    Edge& e = edges[k];
    e.sign = dot(x[e.i], x[e.j]) < 0 ? -1 : 1;
    const Vec2 d = mesh.points[e.j] - mesh.points[e.i];
    e.omega = 0.5 * nu * (scale(e.i) * dot(d, x[e.i]) + e.sign * scale(e.j) * dot(d, x[e.j]));
    terms.cos_omega[k] = std::cos(e.omega), terms.sin_omega[k] = std::sin(e.omega);
  });
  return terms;
}

// The weights of step 2: marks branch triangles (the line field flips an odd number of times
// around them), adds the cotangent weights of the others to their edges, and returns the lumped
// vertex areas A_i (a third of each triangle beside the vertex, branch triangles included).
std::vector<double> weigh_edges(const TriMesh2& mesh,
                                const std::vector<std::array<uint32_t, 3>>& triangle_edges,
                                const std::vector<Edge>& edges, std::vector<double>& weight,
                                std::vector<PhaseTriangle>& kind) {
  kind.assign(mesh.triangles.size(), PhaseTriangle::kRegular);
  std::vector<double> area(mesh.points.size(), 0.0);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    const auto& te = triangle_edges[t];
    const int flips = edges[te[0]].sign * edges[te[1]].sign * edges[te[2]].sign;
    if (flips < 0) kind[t] = PhaseTriangle::kBranch;
    const Vec2 p[3] = {mesh.points[tri[0]], mesh.points[tri[1]], mesh.points[tri[2]]};
    const double a = 0.5 * std::abs(cross(p[1] - p[0], p[2] - p[0]));
    for (int c = 0; c < 3; ++c) area[tri[c]] += a / 3;
    if (flips < 0) continue;  // branch triangles carry no weight (the paper's choice)
    for (int c = 0; c < 3; ++c) {
      const Vec2 u = p[(c + 1) % 3] - p[c], w = p[(c + 2) % 3] - p[c];
      const double s = std::abs(cross(u, w));
      if (s > 0) weight[te[c]] += 0.5 * dot(u, w) / s;  // cot of the angle at c
    }
  }
  return area;
}

// The energy of step 2 on the mesh: one link per edge of non-zero weight; ψ_v = x[2v] +
// i·x[2v + 1].
Level mesh_level(const std::vector<Edge>& edges, const EdgeTerms& terms, std::vector<double> area) {
  Level fine;
  fine.n = area.size();
  fine.mass = std::move(area);  // no self terms on the mesh (Level::self empty)
  for (std::size_t k = 0; k < edges.size(); ++k) {
    const double w = terms.weight[k];
    if (w == 0) continue;
    const Map2 t = transport(edges[k], terms, k);
    fine.links.push_back({edges[k].i,
                          edges[k].j,
                          w,
                          {{{w * t.m[0][0], w * t.m[0][1]}, {w * t.m[1][0], w * t.m[1][1]}}}});
  }
  index_links(fine);
  return fine;
}

// Step 3 of the header: per edge the phase difference that agrees with ψ at both ends, and per
// vertex one real phase lifted along the orientation tree.
std::vector<double> lift_phases(const Eigen::VectorXd& psi, const OrientationTree& tree,
                                std::vector<Edge>& edges) {
  const auto arg = [&](std::size_t v, int sign) {
    return std::atan2(sign * psi[static_cast<Eigen::Index>(2 * v + 1)],
                      psi[static_cast<Eigen::Index>(2 * v)]);
  };
  for_each_in_parallel(edges.size(), [&](std::size_t k) {
    Edge& e = edges[k];
    e.delta = e.omega + wrap(arg(e.j, e.sign) - arg(e.i, 1) - e.omega);
  });
  std::vector<double> lifted(tree.parent_edge.size(), 0.0);
  for (uint32_t v : tree.order) {
    const uint32_t via = tree.parent_edge[v];
    if (via == kNoEdge) {
      lifted[v] = arg(v, 1);
    } else {
      const Edge& e = edges[via];
      const uint32_t from = e.i == v ? e.j : e.i;
      lifted[v] = lifted[from] + difference(e, from);  // s = +1 on tree edges
    }
  }
  return lifted;
}

// Step 4 of the header: per triangle its corner phases and kind (regular, fork, branch).
void corner_phases(const TriMesh2& mesh, const std::vector<Edge>& edges,
                   const std::vector<std::array<uint32_t, 3>>& triangle_edges,
                   const std::vector<double>& lifted, StripePhase& out) {
  out.corner_phase.resize(mesh.triangles.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    const auto& te = triangle_edges[t];  // te[c]: the edge opposite corner c
    const Edge &e01 = edges[te[2]], &e02 = edges[te[1]], &e12 = edges[te[0]];
    const double v0 = lifted[tri[0]];
    const double d01 = difference(e01, tri[0]), d02 = difference(e02, tri[0]);
    if (out.kind[t] == PhaseTriangle::kBranch) {
      BranchPhases b{static_cast<uint32_t>(t), {}};
      for (int c = 0; c < 3; ++c)
        for (int k = 0; k < 3; ++k)
          b.phase[c][k] =
              lifted[tri[c]] + (k == c ? 0.0 : difference(edges[te[3 - c - k]], tri[c]));
      out.corner_phase[t] = b.phase[0];
      out.branches.push_back(b);
      continue;
    }
    // Around a regular triangle the differences add up to 0; to ±2π around a zero of ψ.
    const double loop = d01 + e01.sign * difference(e12, tri[1]) - d02;
    if (std::abs(loop) > std::numbers::pi) {
      const double turn = loop > 0 ? 1.0 : -1.0;
      out.kind[t] = loop > 0 ? PhaseTriangle::kForkPositive : PhaseTriangle::kForkNegative;
      out.corner_phase[t] = {v0, v0 + d01 - turn * kTwoPi / 3, v0 + d02 + turn * kTwoPi / 3};
      continue;
    }
    const std::array<double, 3> vertex{v0, e01.sign * lifted[tri[1]], e02.sign * lifted[tri[2]]};
    const bool agrees = std::abs(vertex[1] - (v0 + d01)) < 1e-6 &&  // whole periods apart or
                        std::abs(vertex[2] - (v0 + d02)) < 1e-6;    // equal up to rounding
    out.corner_phase[t] = agrees ? vertex : std::array<double, 3>{v0, v0 + d01, v0 + d02};
  }
}

}  // namespace

// The steps of the header, in order.
StripePhase solve_stripe_phase(const TensorField2& field, const StripePhaseParams& params) {
  check_params(field, params);
  if (params.subdivision > 1) {  // solved on the refined mesh, sampled through the field's
    SubdividedField fine = subdivide_field(field, params.subdivision, params.frequency_scale);
    StripePhaseParams on_fine = params;
    on_fine.subdivision = 1;
    on_fine.frequency_scale = std::move(fine.values);
    StripePhase phase = solve_stripe_phase(fine.field, on_fine);
    phase.subdivision = params.subdivision;
    return phase;
  }
  const TriMesh2& mesh = field.mesh;
  StripePhase out;
  out.field = params.field;
  out.frequency = kTwoPi / params.period;
  out.frequency_scaled = !params.frequency_scale.empty();
  const double nu = out.frequency;

  std::vector<Edge> edges;
  std::vector<std::array<uint32_t, 3>> triangle_edges;
  collect_edges(mesh, edges, triangle_edges);
  OrientationTree tree;
  // What only builds the mesh's level (the line field, the terms' weights and rotations) is
  // dropped before the solve.
  const Level fine = [&] {
    std::vector<Vec2> x = growth_directions(field, params.field);
    tree = orient_along_tree(mesh.points.size(), edges, x);                    // step 0
    EdgeTerms terms = edge_forms(mesh, x, nu, params.frequency_scale, edges);  // step 1
    std::vector<double> area = weigh_edges(mesh, triangle_edges, edges, terms.weight, out.kind);
    return mesh_level(edges, terms, std::move(area));
  }();
  const double sigma = 1e-3 * nu * nu;
  const Eigen::VectorXd psi = multilevel_minimiser(fine, sigma, params);  // step 2
  out.eigenvalue = rayleigh_quotient(fine, psi);
  corner_phases(mesh, edges, triangle_edges, lift_phases(psi, tree, edges), out);  // steps 3, 4
  return out;
}

double fork_angle(const std::array<double, 3>& b) {
  // The corner whose weight is smallest says which side the point is projected onto from the
  // centroid; θ runs linearly along that side.
  const int k = b[0] <= b[1] && b[0] <= b[2] ? 0 : b[1] <= b[2] ? 1 : 2;
  const double away = 1 - 3 * b[k];  // 0 at the centroid, 1 on the side
  if (away < 1e-12) return 0;
  const int i = (k + 1) % 3, j = (k + 2) % 3;  // the side runs from corner i to corner j
  return kTwoPi / 3 * (i + (b[j] - b[k]) / away);
}

namespace {

// The corner phases triangle `t` of the mesh solved on interpolates at `bary` (a branch
// triangle's continued from the nearest corner), and the fork correction added to them.
const std::array<double, 3>& phases_at(const StripePhase& phase, std::size_t t,
                                       const std::array<double, 3>& bary, double& extra) {
  extra = 0;
  switch (phase.kind[t]) {
    case PhaseTriangle::kRegular:
      break;
    case PhaseTriangle::kForkPositive:
      extra = fork_angle(bary);
      break;
    case PhaseTriangle::kForkNegative:
      extra = -fork_angle(bary);
      break;
    case PhaseTriangle::kBranch: {
      const auto it =
          std::lower_bound(phase.branches.begin(), phase.branches.end(), t,
                           [](const BranchPhases& b, std::size_t at) { return b.triangle < at; });
      const int nearest = bary[0] >= bary[1] && bary[0] >= bary[2] ? 0 : bary[1] >= bary[2] ? 1 : 2;
      if (it != phase.branches.end() && it->triangle == t) return it->phase[nearest];
      break;
    }
  }
  return phase.corner_phase[t];
}

// The phase at `bary` of triangle `t` of the mesh the phase was solved on, whose corners are
// p0, p1, p2.
PhaseSample sample_solved_triangle(const StripePhase& phase, std::size_t t,
                                   const std::array<Vec2, 3>& p,
                                   const std::array<double, 3>& bary) {
  double extra = 0;
  const std::array<double, 3>& c = phases_at(phase, t, bary, extra);
  const Vec2 e1 = p[1] - p[0], e2 = p[2] - p[0];
  const double det = cross(e1, e2);
  PhaseSample s;
  s.phase = bary[0] * c[0] + bary[1] * c[1] + bary[2] * c[2] + extra;
  if (det != 0) {
    const double d1 = c[1] - c[0], d2 = c[2] - c[0];
    s.gradient = {(d1 * e2.y - d2 * e1.y) / det, (d2 * e1.x - d1 * e2.x) / det};
  }
  return s;
}

// i / k for the lattice of a triangle cut k times: the same quotients, looked up for the small
// k the phase mesh uses (the table is filled by the same division).
double lattice_fraction(int i, int k) {
  constexpr int kTabled = kMaxSubdivision;
  static const auto table = [] {
    std::array<std::array<double, kTabled + 1>, kTabled + 1> t{};
    for (int kk = 1; kk <= kTabled; ++kk)
      for (int ii = 0; ii <= kk; ++ii) t[kk][ii] = static_cast<double>(ii) / kk;
    return t;
  }();
  if (k <= kTabled && i >= 0 && i <= k)
    return table[static_cast<std::size_t>(k)][static_cast<std::size_t>(i)];
  return static_cast<double>(i) / k;
}

}  // namespace

SolvedLocation locate_solved(int subdivision, const TriMesh2& mesh, uint32_t triangle,
                             const std::array<double, 3>& bary) {
  const auto& tri = mesh.triangles[triangle];
  const std::array<Vec2, 3> p{mesh.points[tri[0]], mesh.points[tri[1]], mesh.points[tri[2]]};
  const int k = subdivision;
  SolvedLocation at;
  at.subdivision = k;
  if (k <= 1) {
    at.triangle = triangle, at.corner = p, at.bary = bary;
    return at;
  }
  // The sub-triangle holding the point (subdivided_mesh.h), its corners from the lattice.
  const SubTriangle sub = locate_sub_triangle(k, bary);
  for (int c = 0; c < 3; ++c) {
    const double bi = lattice_fraction(sub.corner[c][0], k);
    const double bj = lattice_fraction(sub.corner[c][1], k);
    at.corner[c] = p[0] + bi * (p[1] - p[0]) + bj * (p[2] - p[0]);
  }
  const std::size_t kk = static_cast<std::size_t>(k);
  at.triangle = triangle * kk * kk + sub.local;
  at.bary = sub.bary;
  return at;
}

PhaseSample sample_phase(const StripePhase& phase, const SolvedLocation& at) {
  TL_CHECK(at.subdivision == phase.subdivision, "a location for the phase's subdivision");
  return sample_solved_triangle(phase, at.triangle, at.corner, at.bary);
}

PhaseSample sample_phase(const StripePhase& phase, const SolvedPoint& at, const Vec2& grad_w1,
                         const Vec2& grad_w2) {
  TL_CHECK(at.subdivision == phase.subdivision, "a location for the phase's subdivision");
  double extra = 0;
  const std::array<double, 3>& c = phases_at(phase, at.triangle, at.bary, extra);
  PhaseSample s;
  s.phase = at.bary[0] * c[0] + at.bary[1] * c[1] + at.bary[2] * c[2] + extra;
  // The sub-triangle's weights are k·w1 − i and k·w2 − j ("up"), or 1 − (k·w2 − j),
  // k·w1 − i + k·w2 − j − 1 and 1 − (k·w1 − i) ("down"): the phase's rates along k·∇w1, k·∇w2.
  const double k = at.subdivision;
  const double along1 = at.up ? c[1] - c[0] : c[1] - c[2];
  const double along2 = at.up ? c[2] - c[0] : c[1] - c[0];
  s.gradient = {k * (along1 * grad_w1.x + along2 * grad_w2.x),
                k * (along1 * grad_w1.y + along2 * grad_w2.y)};
  return s;
}

PhaseSample sample_phase(const StripePhase& phase, const TriMesh2& mesh, uint32_t triangle,
                         const std::array<double, 3>& bary) {
  return sample_phase(phase, locate_solved(phase.subdivision, mesh, triangle, bary));
}

}  // namespace tl
