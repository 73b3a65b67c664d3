#include "sources/boussinesq.h"

#include <cmath>
#include <numbers>

namespace tl {

Stress3 boussinesq_stress(double load, double poisson, double x, double y, double z) {
  const double rho2 = x * x + y * y + z * z;
  const double rho = std::sqrt(rho2);
  const double rho3 = rho2 * rho;
  const double rho5 = rho3 * rho2;
  const double rz = rho + z;
  const double k = 1.0 - 2.0 * poisson;
  const double pre = -load / (2.0 * std::numbers::pi * rho2);
  const double tail = (2.0 * rho + z) / (rho * rz * rz);  // (2ρ+z)/(ρ(ρ+z)²)
  const double common = z / rho - rho / rz;               // z/ρ − ρ/(ρ+z)

  Stress3 s;
  s.xx = pre * (3.0 * z * x * x / rho3 - k * (common + x * x * tail));
  s.yy = pre * (3.0 * z * y * y / rho3 - k * (common + y * y * tail));
  s.zz = -3.0 * load * z * z * z / (2.0 * std::numbers::pi * rho5);
  s.xy = pre * (3.0 * x * y * z / rho3 - k * x * y * tail);
  s.xz = -3.0 * load * x * z * z / (2.0 * std::numbers::pi * rho5);
  s.yz = -3.0 * load * y * z * z / (2.0 * std::numbers::pi * rho5);
  return s;
}

Vec3 boussinesq_displacement(double load, double poisson, double shear_modulus, double x, double y,
                             double z) {
  const double rho = std::sqrt(x * x + y * y + z * z);
  const double rho3 = rho * rho * rho;
  const double pre = load / (4.0 * std::numbers::pi * shear_modulus);
  const double k = 1.0 - 2.0 * poisson;
  return {pre * (x * z / rho3 - k * x / (rho * (rho + z))),
          pre * (y * z / rho3 - k * y / (rho * (rho + z))),
          pre * (z * z / rho3 + 2.0 * (1.0 - poisson) / rho)};
}

}  // namespace tl
