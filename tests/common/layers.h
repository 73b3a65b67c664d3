// layers.h — test shorthands for building layers of one kind.
//   Layer l = layer_of<StripeLayer>();  as<StripeLayer>(l).scale.period_px = 8;
#pragma once

#include <variant>

#include "shading/layer.h"

namespace tl::testing {

template <typename Kind>
Layer layer_of() {
  Layer l;
  l.kind = Kind{};
  return l;
}
template <typename Kind>
Kind& as(Layer& l) {
  return std::get<Kind>(l.kind);
}
template <typename Kind>
const Kind& as(const Layer& l) {
  return std::get<Kind>(l.kind);
}

}  // namespace tl::testing
