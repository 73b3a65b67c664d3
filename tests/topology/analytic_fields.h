// analytic_fields.h — closed-form tensor fields for topology tests.
#pragma once

#include <cmath>
#include <functional>

#include "common/grid_field.h"
#include "field/tensor_field.h"
#include "topology/eigen_field.h"

namespace tl::testing {

// A linear field with a single degenerate point at `centre`: locally α = x, β = s·y
// (s = +1 wedge, s = −1 trisector), rotated by `phi` (the tensor rotates with the plane,
// so α + iβ turns by 2φ), with mean stress `mean`.
inline SymTensor2 rotated_linear(Vec2 q, Vec2 centre, double phi, double s, double mean = 0.3) {
  const Vec2 d = q - centre;
  const Vec2 local{std::cos(phi) * d.x + std::sin(phi) * d.y,
                   -std::sin(phi) * d.x + std::cos(phi) * d.y};
  const double al = local.x, be = s * local.y;
  const double c2 = std::cos(2 * phi), s2 = std::sin(2 * phi);
  const double alpha = c2 * al - s2 * be, beta = s2 * al + c2 * be;
  return {mean + alpha, beta, mean - alpha};
}

// An n×n grid over [x0, x0 + size] × [y0, y0 + size] sampling f at its vertices.
inline TensorField2 grid_field(int n, double x0, double y0, double size,
                               const std::function<SymTensor2(Vec2)>& f) {
  return grid_field(n, Vec2{x0, y0}, Vec2{x0 + size, y0 + size}, f);
}

// Any closed-form field on a domain given by an inside test.
class FunctionSource final : public TensorSource {
 public:
  FunctionSource(std::function<SymTensor2(Vec2)> f, std::function<bool(Vec2)> inside)
      : f_(std::move(f)), inside_(std::move(inside)) {}
  std::optional<SymTensor2> sample(Vec2 p) const override {
    if (!inside_(p)) return std::nullopt;
    return f_(p);
  }

 private:
  std::function<SymTensor2(Vec2)> f_;
  std::function<bool(Vec2)> inside_;
};

// Major eigenvectors tangent to circles around the origin, minor ones radial:
// T = 2·e_θ e_θᵀ + 1·e_r e_rᵀ.
inline SymTensor2 circular(Vec2 p) {
  const double r = std::hypot(p.x, p.y);
  const double c = p.x / r, s = p.y / r;
  // e_r = (c, s), e_θ = (−s, c)
  return {2 * s * s + c * c, -2 * s * c + s * c, 2 * c * c + s * s};
}

}  // namespace tl::testing
