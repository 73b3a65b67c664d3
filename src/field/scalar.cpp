#include "field/scalar.h"

#include <algorithm>
#include <cmath>

namespace tl {

const std::vector<std::string>& scalar_names() {
  static const std::vector<std::string> names = {
      "lambda1",    "lambda2",   "tau",    "tauR",          "det",
      "trace",      "von_mises", "tresca", "max_principal", "max_abs_principal",
      "hydrostatic"};
  return names;
}

const char* to_string(Scalar s) {
  const auto i = static_cast<std::size_t>(s);
  return i < scalar_names().size() ? scalar_names()[i].c_str() : "?";
}

bool parse_scalar(const std::string& text, Scalar& out) {
  const auto& names = scalar_names();
  for (std::size_t i = 0; i < names.size(); ++i)
    if (text == names[i]) return out = static_cast<Scalar>(i), true;
  return false;
}

int stress_power(Scalar s) {
  return s == Scalar::kTauR ? 0 : s == Scalar::kDet ? 2 : 1;
}

bool is_signed(Scalar s) {
  return s != Scalar::kTau && s != Scalar::kTauR && s != Scalar::kVonMises && s != Scalar::kTresca;
}

double scalar_value(Scalar s, const Eigen2& e, const Invariants& inv) {
  switch (s) {
    case Scalar::kLambda1:
      return e.lambda1;
    case Scalar::kLambda2:
      return e.lambda2;
    case Scalar::kTau:
      return inv.tau;
    case Scalar::kTauR:
      return inv.tau_r;
    case Scalar::kDet:
      return inv.det;
    case Scalar::kTrace:
      return inv.trace;
    case Scalar::kVonMises:  // plane stress: σ3 = 0
      return std::sqrt(
          std::max(0.0, e.lambda1 * e.lambda1 - e.lambda1 * e.lambda2 + e.lambda2 * e.lambda2));
    case Scalar::kTresca:  // the largest difference of σ1, σ2 and σ3 = 0
      return std::max({e.lambda1 - e.lambda2, std::abs(e.lambda1), std::abs(e.lambda2)});
    case Scalar::kMaxPrincipal:
      return e.lambda1;
    case Scalar::kMaxAbsPrincipal:
      return std::abs(e.lambda1) >= std::abs(e.lambda2) ? e.lambda1 : e.lambda2;
    case Scalar::kHydrostatic:  // the 2-D mean of the in-plane principal stresses
      return 0.5 * (e.lambda1 + e.lambda2);
  }
  return 0;
}

double scalar_value(Scalar s, const SymTensor2& t, double relative_shear_constant) {
  const Eigen2 e = eigen_decompose(t);
  return scalar_value(s, e, compute_invariants(e, relative_shear_constant));
}

}  // namespace tl
