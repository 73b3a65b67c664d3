#include "phase/stripe_phase.h"

#include <Eigen/Sparse>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "core/error.h"
#include "field/eigen2.h"
#include "field/mesh_metrics.h"

namespace tl {
namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

// x into (−π, π].
double wrap(double x) {
  return x - kTwoPi * std::ceil((x - std::numbers::pi) / kTwoPi);
}

struct Edge {
  uint32_t i = 0, j = 0;  // i < j
  double weight = 0;      // cotangent weight from the non-branch triangles beside it
  int sign = 1;           // s_ij = sign⟨X_i, X_j⟩
  double omega = 0;       // ω_ij, in X_i's orientation
  double delta = 0;       // ω̃_ij: the phase difference i → j in X_i's orientation
};

// The edges of the mesh, sorted by (i, j), and per triangle the index of the edge opposite
// each corner (so the result does not depend on hash order).
void collect_edges(const TriMesh2& mesh, std::vector<Edge>& edges,
                   std::vector<std::array<uint32_t, 3>>& triangle_edges) {
  struct Use {
    uint32_t i, j, triangle, corner;
  };
  std::vector<Use> uses;
  uses.reserve(3 * mesh.triangles.size());
  for (uint32_t t = 0; t < mesh.triangles.size(); ++t)
    for (uint32_t c = 0; c < 3; ++c) {
      const uint32_t a = mesh.triangles[t][(c + 1) % 3], b = mesh.triangles[t][(c + 2) % 3];
      uses.push_back({std::min(a, b), std::max(a, b), t, c});
    }
  std::sort(uses.begin(), uses.end(), [](const Use& x, const Use& y) {
    return x.i != y.i ? x.i < y.i : x.j != y.j ? x.j < y.j : x.triangle < y.triangle;
  });
  triangle_edges.assign(mesh.triangles.size(), {0, 0, 0});
  for (std::size_t k = 0; k < uses.size(); ++k) {
    if (k == 0 || uses[k].i != uses[k - 1].i || uses[k].j != uses[k - 1].j)
      edges.push_back({uses[k].i, uses[k].j});
    triangle_edges[uses[k].triangle][uses[k].corner] = static_cast<uint32_t>(edges.size() - 1);
  }
}

constexpr uint32_t kNoEdge = UINT32_MAX;

// The vertices in breadth-first order over the edges (from the lowest index of each connected
// piece) and the edge each was reached by; x is flipped so that every vertex agrees with the
// one it was reached from (step 0 of the header).
struct OrientationTree {
  std::vector<uint32_t> order, parent_edge;
};

OrientationTree orient_along_tree(std::size_t n, const std::vector<Edge>& edges,
                                  std::vector<Vec2>& x) {
  std::vector<uint32_t> start(n + 1, 0), adjacent(2 * edges.size());
  for (const Edge& e : edges) ++start[e.i + 1], ++start[e.j + 1];
  for (std::size_t v = 0; v < n; ++v) start[v + 1] += start[v];
  std::vector<uint32_t> fill(start.begin(), start.end() - 1);
  for (uint32_t k = 0; k < edges.size(); ++k)
    adjacent[fill[edges[k].i]++] = k, adjacent[fill[edges[k].j]++] = k;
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

// The phase difference a → b along `e` in the orientation of X_a.
double difference(const Edge& e, uint32_t a) {
  return a == e.i ? e.delta : -e.sign * e.delta;
}

}  // namespace

double stripe_phase_period(const TriMesh2& mesh, double wanted) {
  return std::max(wanted, 4 * mean_edge_length(mesh));
}

StripePhase solve_stripe_phase(const TensorField2& field, const StripePhaseParams& params) {
  if (!(params.period > 0) || !std::isfinite(params.period))
    throw InputError(
        "", "phase.period",
        "the stripe period must be a positive length, got " + std::to_string(params.period),
        "give the period in the field's units, e.g. a fiftieth of the domain");
  if (params.iterations < 1 || params.iterations > 1000)
    throw InputError("", "phase.iterations", "expected 1 to 1000 inverse iterations", "e.g. 40");
  if (!params.frequency_scale.empty() && params.frequency_scale.size() != field.mesh.points.size())
    throw InputError("", "phase.frequency_scale", "expected one scale per vertex of the field",
                     "leave it empty for an even frequency");
  for (double f : params.frequency_scale)
    if (!(f > 0) || !std::isfinite(f))
      throw InputError("", "phase.frequency_scale",
                       "expected positive finite frequency scales, got " + std::to_string(f),
                       "check the eigenvalue mapping (a > |sigma|)");
  if (params.relaxation < 0 || params.relaxation > 1000)
    throw InputError("", "phase.relaxation", "expected 0 to 1000 relaxation steps", "e.g. 30");
  const TriMesh2& mesh = field.mesh;
  const std::size_t n = mesh.points.size();
  StripePhase out;
  out.field = params.field;
  out.frequency = kTwoPi / params.period;
  out.frequency_scaled = !params.frequency_scale.empty();
  const double nu = out.frequency;

  // The line field the phase grows along: across the stripes' own field.
  std::vector<Vec2> x(n);
  for (std::size_t v = 0; v < n; ++v) {
    const Eigen2 e = eigen_decompose(field.tensors[v]);
    x[v] = params.field == EigenField::kMajor ? e.minor : e.major;
  }

  std::vector<Edge> edges;
  std::vector<std::array<uint32_t, 3>> triangle_edges;
  collect_edges(mesh, edges, triangle_edges);
  const OrientationTree tree = orient_along_tree(n, edges, x);
  for (Edge& e : edges) {
    e.sign = dot(x[e.i], x[e.j]) < 0 ? -1 : 1;
    const Vec2 d = mesh.points[e.j] - mesh.points[e.i];
    const auto scale = [&](uint32_t v) {
      return params.frequency_scale.empty() ? 1.0 : params.frequency_scale[v];
    };
    e.omega = 0.5 * nu * (scale(e.i) * dot(d, x[e.i]) + e.sign * scale(e.j) * dot(d, x[e.j]));
  }
  out.kind.assign(mesh.triangles.size(), PhaseTriangle::kRegular);
  std::vector<double> area(n, 0.0);
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    const auto& te = triangle_edges[t];
    const int flips = edges[te[0]].sign * edges[te[1]].sign * edges[te[2]].sign;
    if (flips < 0) out.kind[t] = PhaseTriangle::kBranch;
    const Vec2 p[3] = {mesh.points[tri[0]], mesh.points[tri[1]], mesh.points[tri[2]]};
    const double a = 0.5 * std::abs(cross(p[1] - p[0], p[2] - p[0]));
    for (int c = 0; c < 3; ++c) area[tri[c]] += a / 3;
    if (flips < 0) continue;  // branch triangles carry no weight (the paper's choice)
    for (int c = 0; c < 3; ++c) {
      const Vec2 u = p[(c + 1) % 3] - p[c], w = p[(c + 2) % 3] - p[c];
      const double s = std::abs(cross(u, w));
      if (s > 0) edges[te[c]].weight += 0.5 * dot(u, w) / s;  // cot of the angle at c
    }
  }

  // A and B as 2n × 2n real matrices: ψ_v = x[2v] + i·x[2v + 1].
  std::vector<Eigen::Triplet<double>> a_entries, b_entries;
  a_entries.reserve(16 * edges.size());
  for (const Edge& e : edges) {
    if (e.weight == 0) continue;
    const double w = e.weight, c = std::cos(e.omega), s = std::sin(e.omega);
    // −w·MᵀR (rows j, columns i) with R the rotation by ω and M = diag(1, sign).
    const double m[2][2] = {{c, -s}, {e.sign * s, e.sign * c}};
    const int i2 = static_cast<int>(2 * e.i), j2 = static_cast<int>(2 * e.j);
    for (int k = 0; k < 2; ++k) {
      a_entries.emplace_back(i2 + k, i2 + k, w);
      a_entries.emplace_back(j2 + k, j2 + k, w);
      for (int l = 0; l < 2; ++l) {
        a_entries.emplace_back(j2 + k, i2 + l, -w * m[k][l]);
        a_entries.emplace_back(i2 + l, j2 + k, -w * m[k][l]);
      }
    }
  }
  double trace_a = 0, trace_b = 0;
  for (const auto& t : a_entries)
    if (t.row() == t.col()) trace_a += t.value();
  for (std::size_t v = 0; v < n; ++v)
    for (int k = 0; k < 2; ++k) {
      b_entries.emplace_back(static_cast<int>(2 * v) + k, static_cast<int>(2 * v) + k, area[v]);
      trace_b += area[v];
    }
  const auto size = static_cast<Eigen::Index>(2 * n);
  Eigen::SparseMatrix<double> A(size, size), B(size, size);
  A.setFromTriplets(a_entries.begin(), a_entries.end());
  B.setFromTriplets(b_entries.begin(), b_entries.end());
  // One factor of K = A + σB serves both steps (σ = ν²/1000: small against the energy of a
  // phase off by a radian per period, large enough that K is well conditioned).
  const double sigma = 1e-3 * nu * nu;
  const Eigen::SparseMatrix<double> K = A + sigma * B;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(K);
  if (solver.info() != Eigen::Success)
    throw InputError("", "phase", "the stripe phase system could not be factored",
                     "check the mesh for degenerate triangles");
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
  // ∂ψ/∂τ = −(A/σB)ψ), repeated. Measured on the two-point load, 257², period 1/50 of the
  // domain: 84 % of the anisotropic points within 10° of the field before, 96 % after 30 steps.
  for (int it = 0; it < params.relaxation; ++it) {
    for (std::size_t v = 0; v < n; ++v) {
      const auto re = static_cast<Eigen::Index>(2 * v), im = re + 1;
      const double r = std::hypot(psi[re], psi[im]);
      if (r > 0) psi[re] /= r, psi[im] /= r;
    }
    psi = solver.solve(sigma * (B * psi));
  }
  out.eigenvalue = psi.dot(A * psi) / psi.dot(B * psi);  // the Rayleigh quotient of the result

  // Per edge the phase difference that agrees with ψ at both ends, and per vertex one real
  // phase lifted along the orientation tree (step 3 of the header).
  const auto arg = [&](std::size_t v, int sign) {
    return std::atan2(sign * psi[static_cast<Eigen::Index>(2 * v + 1)],
                      psi[static_cast<Eigen::Index>(2 * v)]);
  };
  for (Edge& e : edges) e.delta = e.omega + wrap(arg(e.j, e.sign) - arg(e.i, 1) - e.omega);
  std::vector<double> lifted(n, 0.0);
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

  // Per triangle corner phases and kind (step 4 of the header).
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

PhaseSample sample_phase(const StripePhase& phase, const TriMesh2& mesh, uint32_t triangle,
                         const std::array<double, 3>& bary) {
  const std::array<double, 3>* c = &phase.corner_phase[triangle];
  double extra = 0;
  switch (phase.kind[triangle]) {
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
          std::lower_bound(phase.branches.begin(), phase.branches.end(), triangle,
                           [](const BranchPhases& b, uint32_t t) { return b.triangle < t; });
      const int nearest = bary[0] >= bary[1] && bary[0] >= bary[2] ? 0 : bary[1] >= bary[2] ? 1 : 2;
      if (it != phase.branches.end() && it->triangle == triangle) c = &it->phase[nearest];
      break;
    }
  }
  const auto& tri = mesh.triangles[triangle];
  const Vec2 e1 = mesh.points[tri[1]] - mesh.points[tri[0]];
  const Vec2 e2 = mesh.points[tri[2]] - mesh.points[tri[0]];
  const double det = cross(e1, e2);
  PhaseSample s;
  s.phase = bary[0] * (*c)[0] + bary[1] * (*c)[1] + bary[2] * (*c)[2] + extra;
  if (det != 0) {
    const double d1 = (*c)[1] - (*c)[0], d2 = (*c)[2] - (*c)[0];
    s.gradient = {(d1 * e2.y - d2 * e1.y) / det, (d2 * e1.x - d1 * e2.x) / det};
  }
  return s;
}

}  // namespace tl
