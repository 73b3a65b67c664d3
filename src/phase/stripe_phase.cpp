#include "phase/stripe_phase.h"

#include <Eigen/Sparse>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "core/error.h"
#include "field/eigen2.h"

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

// The phase difference a → b along `e` in the orientation of X_a.
double difference(const Edge& e, uint32_t a) {
  return a == e.i ? e.delta : -e.sign * e.delta;
}

}  // namespace

StripePhase solve_stripe_phase(const TensorField2& field, const StripePhaseParams& params) {
  if (!(params.period > 0) || !std::isfinite(params.period))
    throw InputError(
        "", "phase.period",
        "the stripe period must be a positive length, got " + std::to_string(params.period),
        "give the period in the field's units, e.g. a fiftieth of the domain");
  if (params.iterations < 1 || params.iterations > 1000)
    throw InputError("", "phase.iterations", "expected 1 to 1000 inverse iterations", "e.g. 40");
  const TriMesh2& mesh = field.mesh;
  const std::size_t n = mesh.points.size();
  StripePhase out;
  out.field = params.field;
  out.frequency = kTwoPi / params.period;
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
  for (Edge& e : edges) {
    e.sign = dot(x[e.i], x[e.j]) < 0 ? -1 : 1;
    const Vec2 d = mesh.points[e.j] - mesh.points[e.i];
    e.omega = 0.5 * nu * (dot(d, x[e.i]) + e.sign * dot(d, x[e.j]));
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
  // A shift that makes A + εB positive definite without moving the smallest eigenvector.
  const double epsilon = 1e-8 * (trace_a > 0 && trace_b > 0 ? trace_a / trace_b : 1.0);
  const Eigen::SparseMatrix<double> K = A + epsilon * B;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(K);
  if (solver.info() != Eigen::Success)
    throw InputError("", "phase", "the stripe phase system could not be factored",
                     "check the mesh for degenerate triangles");
  Eigen::VectorXd psi(size);
  for (Eigen::Index k = 0; k < size; ++k) psi[k] = std::cos(0.7 * static_cast<double>(k) + 0.3);
  for (int it = 0; it < params.iterations; ++it) {
    psi = solver.solve(B * psi);
    psi /= std::sqrt(psi.dot(B * psi));
  }
  out.eigenvalue = psi.dot(A * psi);  // ψᵀBψ = 1

  // Per edge the phase difference that agrees with ψ at both ends (step 3 of the header).
  const auto arg = [&](std::size_t v, int sign) {
    return std::atan2(sign * psi[static_cast<Eigen::Index>(2 * v + 1)],
                      psi[static_cast<Eigen::Index>(2 * v)]);
  };
  for (Edge& e : edges) e.delta = e.omega + wrap(arg(e.j, e.sign) - arg(e.i, 1) - e.omega);

  out.corner_phase.resize(mesh.triangles.size());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    const auto& tri = mesh.triangles[t];
    const auto& te = triangle_edges[t];  // te[c]: the edge opposite corner c
    const Edge &e01 = edges[te[2]], &e02 = edges[te[1]], &e12 = edges[te[0]];
    const double a0 = arg(tri[0], 1);
    const double d01 = difference(e01, tri[0]), d02 = difference(e02, tri[0]);
    out.corner_phase[t] = {a0, a0 + d01, a0 + d02};
    if (out.kind[t] == PhaseTriangle::kBranch) continue;
    // Around a regular triangle the differences add up to 0; to ±2π around a zero of ψ.
    const double loop = d01 + e01.sign * difference(e12, tri[1]) - d02;
    if (std::abs(loop) > std::numbers::pi) out.kind[t] = PhaseTriangle::kFork;
  }
  return out;
}

}  // namespace tl
