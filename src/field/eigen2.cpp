#include "field/eigen2.h"

#include <cmath>

namespace tl {

Eigen2 eigen_decompose(const SymTensor2& t) {
  const double mean = 0.5 * (t.xx + t.yy);
  const double alpha = t.alpha();
  const double beta = t.beta();
  const double radius = std::hypot(alpha, beta);  // half the eigenvalue gap

  Eigen2 e;
  e.lambda1 = mean + radius;
  e.lambda2 = mean - radius;
  e.isotropic = radius == 0.0;
  const double theta = 0.5 * std::atan2(beta, alpha);  // atan2(0, 0) = 0 by IEEE rules
  e.major = {std::cos(theta), std::sin(theta)};
  e.minor = {-e.major.y, e.major.x};
  return e;
}

Eigen2 eigen_decompose_fast(const SymTensor2& t) {
  const double mean = 0.5 * (t.xx + t.yy);
  const double alpha = t.alpha();
  const double beta = t.beta();
  const double radius = std::sqrt(alpha * alpha + beta * beta);

  Eigen2 e;
  e.lambda1 = mean + radius;
  e.lambda2 = mean - radius;
  e.isotropic = radius == 0.0;
  if (e.isotropic) {
    e.major = {1, 0};  // θ = 0, as eigen_decompose
  } else {
    const double c2 = alpha / radius, s2 = beta / radius;
    if (alpha >= 0) {
      const double c = std::sqrt(0.5 * (1 + c2));
      e.major = {c, s2 / (2 * c)};
    } else {
      const double s = std::copysign(std::sqrt(0.5 * (1 - c2)), beta);
      e.major = {s2 / (2 * s), s};
    }
  }
  e.minor = {-e.major.y, e.major.x};
  return e;
}

}  // namespace tl
