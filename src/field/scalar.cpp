#include "field/scalar.h"

namespace tl {

const std::vector<std::string>& scalar_names() {
  static const std::vector<std::string> names = {"lambda1", "lambda2", "tau",
                                                 "tauR",    "det",     "trace"};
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
  }
  return 0;
}

double scalar_value(Scalar s, const SymTensor2& t, double relative_shear_constant) {
  const Eigen2 e = eigen_decompose(t);
  return scalar_value(s, e, compute_invariants(e, relative_shear_constant));
}

}  // namespace tl
