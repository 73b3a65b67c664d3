#include "cells/barycentroid.h"

#include "field/geometry2.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tl {

std::vector<double> mean_value_coordinates(const std::vector<Vec2>& poly, Vec2 x) {
  const std::size_t n = poly.size();
  std::vector<double> b(n, 0.0);
  std::vector<Vec2> s(n);
  std::vector<double> r(n);
  for (std::size_t i = 0; i < n; ++i) {
    s[i] = poly[i] - x;
    r[i] = length(s[i]);
    if (r[i] == 0) {  // x is a vertex
      b[i] = 1;
      return b;
    }
  }
  std::vector<double> tan_half(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    const double area2 = cross(s[i], s[j]), d = dot(s[i], s[j]);
    if (area2 == 0 && d < 0) {  // x on the edge i–j: linear interpolation
      const double w = r[j] / (r[i] + r[j]);
      b[i] = w, b[j] = 1 - w;
      return b;
    }
    tan_half[i] = area2 / (r[i] * r[j] + d);  // tan(α_i / 2), the stable form
  }
  double sum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    b[i] = (tan_half[(i + n - 1) % n] + tan_half[i]) / r[i];
    sum += b[i];
  }
  for (double& v : b) v /= sum;
  return b;
}

BarycentroidResult barycentroid(const std::vector<Vec2>& poly, const std::vector<Vec2>& candidates,
                                const std::vector<std::vector<Vec2>>& holes) {
  const std::size_t n = poly.size();
  // Diffusion embedding of the boundary vertices.
  std::vector<double> arc(n, 0.0);
  for (std::size_t i = 1; i < n; ++i) arc[i] = arc[i - 1] + length(poly[i] - poly[i - 1]);
  const double L = arc.back() + length(poly.front() - poly.back());
  const double lambda1 = std::pow(2 * std::numbers::pi / L, 2), t = 1 / (8 * lambda1);
  std::vector<double> weights;
  for (int k = 1; k < 64; ++k) {
    const double w = std::exp(-std::pow(2 * std::numbers::pi * k / L, 2) * t);
    if (w <= 1e-6) break;
    weights.push_back(w);
  }
  const std::size_t dims = 2 * weights.size();
  std::vector<double> E(n * dims);
  const double norm = std::sqrt(2.0 / L);  // orthonormal eigenfunctions on the curve
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t k = 0; k < weights.size(); ++k) {
      const double phase = 2 * std::numbers::pi * static_cast<double>(k + 1) * arc[i] / L;
      E[i * dims + 2 * k] = weights[k] * norm * std::cos(phase);
      E[i * dims + 2 * k + 1] = weights[k] * norm * std::sin(phase);
    }
  const auto inside = [&](Vec2 p) {
    if (!point_in_polygon(poly, p)) return false;
    for (const auto& h : holes)
      if (point_in_polygon(h, p)) return false;
    return true;
  };
  // E again, coordinate-major: the distance loop below runs over the vertices innermost, each
  // vertex's sum still taken coordinate by coordinate in order (the same bits), as vector code.
  std::vector<double> E_by_coordinate(dims * n);
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t d = 0; d < dims; ++d) E_by_coordinate[d * n + i] = E[i * dims + d];
  std::vector<double> P(dims), d2(n);
  // Each boundary vertex stands for half of each edge beside it: an arc-length mean, not a
  // mean over however the boundary happens to be sampled.
  std::vector<double> wj(n);
  for (std::size_t j = 0; j < n; ++j)
    wj[j] =
        0.5 * (length(poly[j] - poly[(j + n - 1) % n]) + length(poly[(j + 1) % n] - poly[j])) / L;
  const auto f = [&](Vec2 x) {
    const std::vector<double> b = mean_value_coordinates(poly, x);
    std::fill(P.begin(), P.end(), 0.0);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t d = 0; d < dims; ++d) P[d] += b[i] * E[i * dims + d];
    std::fill(d2.begin(), d2.end(), 0.0);
    for (std::size_t d = 0; d < dims; ++d) {
      const double p = P[d];
      const double* e = &E_by_coordinate[d * n];
      for (std::size_t j = 0; j < n; ++j) d2[j] += (p - e[j]) * (p - e[j]);
    }
    double total = 0;
    for (std::size_t j = 0; j < n; ++j) total += wj[j] * std::sqrt(d2[j]);
    return total;
  };

  BarycentroidResult best;
  best.mean_distance = 1e300;
  for (const Vec2& c : candidates) {
    const double v = f(c);
    if (v < best.mean_distance) best.mean_distance = v, best.point = c;
  }
  // Gradient descent with central-difference gradients and backtracking.
  double extent = 0;
  for (const Vec2& p : poly) extent = std::max(extent, length(p - best.point));
  double step = 0.05 * extent;
  const double h = 1e-7 * extent, min_step = 1e-9 * extent;
  Vec2 x = best.point;
  double fx = best.mean_distance;
  for (int it = 0; it < 200 && step > min_step; ++it) {
    const Vec2 g{(f({x.x + h, x.y}) - f({x.x - h, x.y})) / (2 * h),
                 (f({x.x, x.y + h}) - f({x.x, x.y - h})) / (2 * h)};
    const double gl = length(g);
    if (!(gl > 0)) break;
    const Vec2 trial = x - (step / gl) * g;
    const double ft = inside(trial) ? f(trial) : 1e300;
    if (ft < fx) {
      x = trial, fx = ft, step *= 1.5;
      best.refined = true;
    } else {
      step *= 0.5;
    }
    best.iterations = it + 1;
  }
  best.point = x;
  best.mean_distance = fx;
  return best;
}

}  // namespace tl
