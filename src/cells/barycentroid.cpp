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

namespace {

// f(x) of step 3: the arc-length mean of the interior distances from x to the boundary
// vertices, through the diffusion embedding of step 1 and the mean value coordinates of step 2.
class MeanInteriorDistance {
 public:
  MeanInteriorDistance(const std::vector<Vec2>& poly, const std::vector<std::vector<Vec2>>& holes)
      : poly_(poly), holes_(holes), n_(poly.size()) {
    std::vector<double> arc(n_, 0.0);
    for (std::size_t i = 1; i < n_; ++i) arc[i] = arc[i - 1] + length(poly[i] - poly[i - 1]);
    const double L = arc.back() + length(poly.front() - poly.back());
    const double lambda1 = std::pow(2 * std::numbers::pi / L, 2), t = 1 / (8 * lambda1);
    std::vector<double> weights;
    for (int k = 1; k < 64; ++k) {
      const double w = std::exp(-std::pow(2 * std::numbers::pi * k / L, 2) * t);
      if (w <= 1e-6) break;
      weights.push_back(w);
    }
    dims_ = 2 * weights.size();
    E_.resize(n_ * dims_);
    const double norm = std::sqrt(2.0 / L);  // orthonormal eigenfunctions on the curve
    for (std::size_t i = 0; i < n_; ++i)
      for (std::size_t k = 0; k < weights.size(); ++k) {
        const double phase = 2 * std::numbers::pi * static_cast<double>(k + 1) * arc[i] / L;
        E_[i * dims_ + 2 * k] = weights[k] * norm * std::cos(phase);
        E_[i * dims_ + 2 * k + 1] = weights[k] * norm * std::sin(phase);
      }
    // E again, coordinate-major: the distance loop runs over the vertices innermost (vector
    // code), each vertex's sum still taken coordinate by coordinate in order.
    E_by_coordinate_.resize(dims_ * n_);
    for (std::size_t i = 0; i < n_; ++i)
      for (std::size_t d = 0; d < dims_; ++d) E_by_coordinate_[d * n_ + i] = E_[i * dims_ + d];
    P_.resize(dims_);
    d2_.resize(n_);
    // Each boundary vertex stands for half of each edge beside it: an arc-length mean, not a
    // mean over however the boundary happens to be sampled.
    w_.resize(n_);
    for (std::size_t j = 0; j < n_; ++j)
      w_[j] = 0.5 *
              (length(poly[j] - poly[(j + n_ - 1) % n_]) + length(poly[(j + 1) % n_] - poly[j])) /
              L;
  }

  double operator()(Vec2 x) {
    const std::vector<double> b = mean_value_coordinates(poly_, x);
    std::fill(P_.begin(), P_.end(), 0.0);
    for (std::size_t i = 0; i < n_; ++i)
      for (std::size_t d = 0; d < dims_; ++d) P_[d] += b[i] * E_[i * dims_ + d];
    std::fill(d2_.begin(), d2_.end(), 0.0);
    for (std::size_t d = 0; d < dims_; ++d) {
      const double p = P_[d];
      const double* e = &E_by_coordinate_[d * n_];
      for (std::size_t j = 0; j < n_; ++j) d2_[j] += (p - e[j]) * (p - e[j]);
    }
    double total = 0;
    for (std::size_t j = 0; j < n_; ++j) total += w_[j] * std::sqrt(d2_[j]);
    return total;
  }

  bool inside(Vec2 p) const {
    if (!point_in_polygon(poly_, p)) return false;
    for (const auto& h : holes_)
      if (point_in_polygon(h, p)) return false;
    return true;
  }

 private:
  const std::vector<Vec2>& poly_;
  const std::vector<std::vector<Vec2>>& holes_;
  std::size_t n_, dims_ = 0;
  std::vector<double> E_, E_by_coordinate_, P_, d2_, w_;
};

struct Descent {
  Vec2 point;
  double value = 0;
  int iterations = 0;
  bool moved = false;
};

// Newton's method from x (f is smooth inside the polygon and, near a minimum, close to a
// quadratic): gradient and Hessian by central differences at h (six evaluations), the Newton
// step where the Hessian is positive definite, else down the gradient; each step halved until
// it lowers f and stays inside. A handful of steps, where the normalized gradient steps this
// replaced zig-zagged for 130 on the 513² field's cells (two thirds of the cells stage's time).
Descent newton_descent(MeanInteriorDistance& f, Vec2 x, double fx, double extent) {
  // h: the differences' rounding (about ε·f/h²) and truncation (h² times f's fourth
  // derivative) both far below the precision a glyph's place needs; min_step: where it stops.
  const double h = 1e-4 * extent, min_step = 1e-9 * extent, max_step = 0.25 * extent;
  Descent r{x, fx, 0, false};
  for (int it = 0; it < 50; ++it) {
    const double fxp = f({x.x + h, x.y}), fxm = f({x.x - h, x.y});
    const double fyp = f({x.x, x.y + h}), fym = f({x.x, x.y - h});
    const double fpp = f({x.x + h, x.y + h}), fmm = f({x.x - h, x.y - h});
    const Vec2 g{(fxp - fxm) / (2 * h), (fyp - fym) / (2 * h)};
    const double hxx = (fxp - 2 * fx + fxm) / (h * h), hyy = (fyp - 2 * fx + fym) / (h * h);
    // f(x + h(1, 1)) + f(x − h(1, 1)) − 2 f(x) = h² (f_xx + 2 f_xy + f_yy) + O(h⁴)
    const double hxy = 0.5 * ((fpp + fmm - 2 * fx) / (h * h) - hxx - hyy);
    const double det = hxx * hyy - hxy * hxy, gl = length(g);
    if (!(gl > 0)) break;
    Vec2 d = det > 0 && hxx > 0
                 ? Vec2{-(hyy * g.x - hxy * g.y) / det, -(hxx * g.y - hxy * g.x) / det}
                 : (-0.05 * extent / gl) * g;
    if (const double dl = length(d); dl > max_step) d = (max_step / dl) * d;
    bool moved = false;
    for (double a = 1; a * length(d) >= min_step; a *= 0.5) {
      const Vec2 trial = x + a * d;
      const double ft = f.inside(trial) ? f(trial) : 1e300;
      if (ft < fx) {
        x = trial, fx = ft, moved = true;
        break;
      }
    }
    r.iterations = it + 1;
    if (!moved) break;  // no lower point a step of min_step or more away: converged
    r.point = x, r.value = fx, r.moved = true;
  }
  return r;
}

}  // namespace

double mean_interior_distance(const std::vector<Vec2>& polygon, Vec2 x) {
  MeanInteriorDistance f(polygon, {});
  return f(x);
}

BarycentroidResult barycentroid(const std::vector<Vec2>& poly, const std::vector<Vec2>& candidates,
                                const std::vector<std::vector<Vec2>>& holes) {
  MeanInteriorDistance f(poly, holes);
  std::vector<std::pair<double, std::size_t>> ranked(candidates.size());
  for (std::size_t i = 0; i < candidates.size(); ++i) ranked[i] = {f(candidates[i]), i};
  // f has more than one minimum in cells around holes or with long arms (measured on the
  // plate with a hole and the cantilever): Newton from each of the best few candidates, the
  // lowest end kept (ties: the better-ranked start).
  constexpr std::size_t kStarts = 4;
  const std::size_t starts = std::min(kStarts, ranked.size());
  std::partial_sort(ranked.begin(), ranked.begin() + static_cast<std::ptrdiff_t>(starts),
                    ranked.end());
  BarycentroidResult best;
  best.mean_distance = 1e300;
  for (std::size_t k = 0; k < starts; ++k) {
    const Vec2 start = candidates[ranked[k].second];
    double extent = 0;
    for (const Vec2& p : poly) extent = std::max(extent, length(p - start));
    const Descent d = newton_descent(f, start, ranked[k].first, extent);
    best.iterations += d.iterations;
    if (d.value < best.mean_distance) {
      best.point = d.point, best.mean_distance = d.value;
      best.refined = d.moved;
    }
  }
  return best;
}

}  // namespace tl
