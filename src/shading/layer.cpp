#include "shading/layer.h"

namespace tl {

Rgba shade(const Layer& layer, const ShadingPoint& p) {
  Rgba c = layer.kind == LayerKind::kDebug ? shade_debug(layer.debug, p)
                                           : shade_stripes(layer.stripes, p);
  c.r *= layer.opacity, c.g *= layer.opacity, c.b *= layer.opacity, c.a *= layer.opacity;
  return c;
}

Rgba shade_layers(const std::vector<Layer>& layers, const ShadingPoint& p) {
  Rgba result;  // transparent: an empty layer list shows the background
  for (const Layer& layer : layers) result = over(shade(layer, p), result);
  return result;
}

}  // namespace tl
