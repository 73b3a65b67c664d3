#include "cells/parameterize.h"

#include <Eigen/Sparse>
#include <Eigen/SparseLU>
#include <cmath>

namespace tl {

std::vector<Vec2> map_quad_to_unit_square(const QuadMapInput& in, int* flipped) {
  const auto& pts = *in.points;
  const auto& tris = *in.triangles;
  const std::size_t nb = in.boundary_points, n = pts.size();
  const auto& c = in.corners;
  // The corners must follow each other around the loop: the four side lengths (in points)
  // are positive and add up to the loop.
  if (nb < 4) return {};
  std::size_t around = 0;
  for (int k = 0; k < 4; ++k) {
    if (c[k] >= nb) return {};
    const std::size_t side = (c[(k + 1) % 4] + nb - c[k]) % nb;
    if (side == 0) return {};
    around += side;
  }
  if (around != nb) return {};
  std::vector<Vec2> st(n);
  // Boundary: each side by arc length. Side k runs from corner k to corner k+1.
  const Vec2 square[4] = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  for (int k = 0; k < 4; ++k) {
    const std::size_t a = c[k], b = c[(k + 1) % 4];
    const std::size_t count = (b + nb - a) % nb;
    double total = 0;
    for (std::size_t i = 0; i < count; ++i)
      total += length(pts[(a + i + 1) % nb] - pts[(a + i) % nb]);
    double run = 0;
    for (std::size_t i = 0; i < count; ++i) {
      const double f = total > 0 ? run / total : 0;
      st[(a + i) % nb] = square[k] + f * (square[(k + 1) % 4] - square[k]);
      run += length(pts[(a + i + 1) % nb] - pts[(a + i) % nb]);
    }
  }
  if (n > nb) {
    // Mean value weights, assembled per triangle corner.
    std::vector<Eigen::Triplet<double>> entries;
    std::vector<double> diag(n, 0.0);
    Eigen::VectorXd bu = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(n - nb)), bv = bu;
    const auto add = [&](uint32_t i, uint32_t j, double w) {
      if (i < nb) return;  // boundary rows are fixed
      diag[i] += w;
      if (j < nb) {
        bu[static_cast<Eigen::Index>(i - nb)] += w * st[j].x;
        bv[static_cast<Eigen::Index>(i - nb)] += w * st[j].y;
      } else {
        entries.emplace_back(static_cast<int>(i - nb), static_cast<int>(j - nb), -w);
      }
    };
    for (const auto& t : tris) {
      for (int k = 0; k < 3; ++k) {
        const uint32_t i = t[k], j = t[(k + 1) % 3], l = t[(k + 2) % 3];
        // At vertex i, the triangle's angle between edges i→j and i→l; tan(θ/2) = (1 − cos)/sin.
        const Vec2 e1 = pts[j] - pts[i], e2 = pts[l] - pts[i];
        const double l1 = length(e1), l2 = length(e2);
        if (l1 == 0 || l2 == 0) continue;
        const double cosv = dot(e1, e2) / (l1 * l2), sinv = std::abs(cross(e1, e2)) / (l1 * l2);
        const double half_tan = sinv > 0 ? (1 - cosv) / sinv : 0;
        add(i, j, half_tan / l1);
        add(i, l, half_tan / l2);
      }
    }
    for (std::size_t i = nb; i < n; ++i)
      entries.emplace_back(static_cast<int>(i - nb), static_cast<int>(i - nb), diag[i]);
    Eigen::SparseMatrix<double> A(static_cast<Eigen::Index>(n - nb),
                                  static_cast<Eigen::Index>(n - nb));
    A.setFromTriplets(entries.begin(), entries.end());
    Eigen::SparseLU<Eigen::SparseMatrix<double>> lu;
    lu.compute(A);
    if (lu.info() != Eigen::Success) return {};
    const Eigen::VectorXd u = lu.solve(bu), v = lu.solve(bv);
    if (lu.info() != Eigen::Success) return {};
    for (std::size_t i = nb; i < n; ++i)
      st[i] = {u[static_cast<Eigen::Index>(i - nb)], v[static_cast<Eigen::Index>(i - nb)]};
  }
  if (flipped) {
    *flipped = 0;
    for (const auto& t : tris) *flipped += cross(st[t[1]] - st[t[0]], st[t[2]] - st[t[0]]) < 0;
  }
  return st;
}

}  // namespace tl
