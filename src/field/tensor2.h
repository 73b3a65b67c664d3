// tensor2.h — a symmetric 2×2 tensor [[xx, xy], [xy, yy]].
//
// The deviatoric pair α = (xx − yy)/2, β = xy is what topology works with: the tensor is
// isotropic (degenerate, λ1 = λ2) exactly where α = β = 0.
#pragma once

namespace tl {

struct SymTensor2 {
  double xx = 0, xy = 0, yy = 0;

  double alpha() const { return 0.5 * (xx - yy); }
  double beta() const { return xy; }
  double trace() const { return xx + yy; }
  double det() const { return xx * yy - xy * xy; }

  bool operator==(const SymTensor2&) const = default;
};

inline SymTensor2 operator+(const SymTensor2& a, const SymTensor2& b) {
  return {a.xx + b.xx, a.xy + b.xy, a.yy + b.yy};
}
inline SymTensor2 operator*(double s, const SymTensor2& a) {
  return {s * a.xx, s * a.xy, s * a.yy};
}

}  // namespace tl
