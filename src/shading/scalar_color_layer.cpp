#include "shading/scalar_color_layer.h"

namespace tl {

double scalar_value(Scalar2 s, const Eigen2& e, const Invariants& inv) {
  switch (s) {
    case Scalar2::kLambda1:
      return e.lambda1;
    case Scalar2::kLambda2:
      return e.lambda2;
    case Scalar2::kTau:
      return inv.tau;
    case Scalar2::kTauR:
      return inv.tau_r;
    case Scalar2::kDet:
      return inv.det;
    case Scalar2::kTrace:
      return inv.trace;
  }
  return 0;
}

Rgba shade_scalar_color(const ScalarColorLayer& layer, const ShadingPoint& p) {
  const double v = scalar_value(layer.scalar, p.eigen, p.invariants);
  const double x = layer.hi > layer.lo ? (v - layer.lo) / (layer.hi - layer.lo) : 0.5;
  return opaque(evaluate(layer.map, x));
}

}  // namespace tl
