#include "shading/layer.h"

namespace tl {
namespace {

Rgba shade_kind(const Layer& layer, LayerKind kind, const ShadingPoint& p) {
  switch (kind) {
    case LayerKind::kDebug:
      return shade_debug(layer.debug, p);
    case LayerKind::kColor:
      return shade_scalar_color(layer.color, p);
    case LayerKind::kStripes:
      return shade_stripes(layer.stripes, p);
    case LayerKind::kWeave:
      return shade_weave(layer.weave, p);
    case LayerKind::kKnit:
      return shade_knit(layer.knit, p);
    case LayerKind::kShear:
      return shade_shear(layer.shear, p);
    case LayerKind::kNoise:
      return shade_noise(layer.noise, p);
    case LayerKind::kTopology:
      return shade_topology(layer.topology, p);
  }
  return {};
}

}  // namespace

Rgba shade(const Layer& layer, const ShadingPoint& p) {
  LayerKind kind = layer.kind;
  if (p.cls == CellClass::kDegenerate && layer.degenerate != DegenerateCells::kPattern) {
    if (layer.degenerate == DegenerateCells::kSkip) return {};
    kind = LayerKind::kNoise;
  }
  return layer.opacity * shade_kind(layer, kind, p);
}

Rgba shade_layers(const std::vector<Layer>& layers, const ShadingPoint& p) {
  Rgba result;  // transparent: an empty layer list shows the background
  for (const Layer& layer : layers) {
    const Rgba c = shade(layer, p);
    result = layer.blend == BlendMode::kMultiply ? multiply(c, result) : over(c, result);
  }
  return result;
}

}  // namespace tl
