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

}  // namespace tl
