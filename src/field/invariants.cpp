#include "field/invariants.h"

#include <cmath>
#include <string>

#include "core/error.h"

namespace tl {

Invariants compute_invariants(const Eigen2& e, double A) {
  Invariants inv;
  inv.tau = std::abs(e.lambda1 - e.lambda2);
  inv.tau_r = inv.tau / std::sqrt(e.lambda1 * e.lambda1 + e.lambda2 * e.lambda2 + A * A);
  inv.det = e.lambda1 * e.lambda2;
  inv.trace = e.lambda1 + e.lambda2;
  return inv;
}

double EigenvalueMapping::operator()(double lambda) const {
  return a + sigma * std::tanh(lambda / lambda_ref);
}

void EigenvalueMapping::validate(const char* where) const {
  if (!std::isfinite(a) || !std::isfinite(sigma) || a <= std::abs(sigma)) {
    throw InputError("", where,
                     "eigenvalue mapping F(λ) = a + σ·tanh(λ) must stay positive; got a = " +
                         std::to_string(a) + ", σ = " + std::to_string(sigma),
                     "choose a > |σ| (the defaults are a = 1, σ = 0.8)");
  }
}

void validate_relative_shear_constant(double A, const char* where) {
  if (!std::isfinite(A) || A <= 0) {
    throw InputError("", where,
                     "the relative-shear constant A must be positive; got " + std::to_string(A),
                     "use a positive value, e.g. 1");
  }
}

}  // namespace tl
