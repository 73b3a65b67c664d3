#include "shading/layer.h"

#include <type_traits>

#include <utility>

namespace tl {
namespace {

// Calls f(K{}) for every kind K of LayerKind, in order.
template <typename F, std::size_t... I>
void for_each_kind(F&& f, std::index_sequence<I...>) {
  (f(std::variant_alternative_t<I, LayerKind>{}), ...);
}
template <typename F>
void for_each_kind(F&& f) {
  for_each_kind(f, std::make_index_sequence<std::variant_size_v<LayerKind>>{});
}

Rgba shade_kind(const LayerKind& kind, const ShadingPoint& p, const TopologyGeometry* overlay) {
  return std::visit(
      [&](const auto& k) -> Rgba {
        if constexpr (std::is_same_v<std::decay_t<decltype(k)>, TopologyLayer>)
          return shade(k, overlay, p);
        else
          return shade(k, p);
      },
      kind);
}

}  // namespace

const std::vector<std::string>& layer_type_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for_each_kind([&](const auto& k) { out.push_back(k.kType); });
    return out;
  }();
  return names;
}

void read_layer_kind(const std::string& type, JsonReader& r, LayerKind& kind,
                     const LayerReadContext& context) {
  for_each_kind([&](auto k) {
    if (type != k.kType) return;
    read_params(r, k, context);
    kind = std::move(k);
  });
}

GlobalPhaseUse global_phase_use(const Layer& layer) {
  return std::visit(
      [](const auto& k) -> GlobalPhaseUse {
        using K = std::decay_t<decltype(k)>;
        if constexpr (std::is_same_v<K, StripeLayer>) {
          if (k.coordinates != PatternCoordinates::kGlobal) return {};
          const bool major = k.direction == StripeDirection::kMajor;
          return {{major ? 0 : k.scale.period_px, major ? k.scale.period_px : 0}, k.scale};
        } else if constexpr (requires {
                               k.coordinates;
                               k.scale;
                             }) {  // both, as pattern_frame
          if (k.coordinates != PatternCoordinates::kGlobal) return {};
          return {{k.scale.period_px, k.scale.period_px}, k.scale};
        } else {
          return {};
        }
      },
      layer.kind);
}

void set_field_scale(Layer& layer, double lambda_ref) {
  std::visit(
      [&](auto& k) {
        if constexpr (requires { k.scale.mapping; }) k.scale.mapping.lambda_ref = lambda_ref;
      },
      layer.kind);
}

Rgba shade(const Layer& layer, const ShadingPoint& p, const TopologyGeometry* overlay) {
  if (p.cls == CellClass::kDegenerate && layer.degenerate != DegenerateCells::kPattern) {
    if (layer.degenerate == DegenerateCells::kSkip) return {};
    static const NoiseLayer kDegenerateNoise;  // the default grain (§5.2)
    const NoiseLayer* own = std::get_if<NoiseLayer>(&layer.kind);
    return layer.opacity * shade(own ? *own : kDegenerateNoise, p);
  }
  return layer.opacity * shade_kind(layer.kind, p, overlay);
}

Rgba shade_layers(const std::vector<PreparedLayer>& layers, const ShadingPoint& p) {
  Rgba result;  // transparent: an empty layer list shows the background
  for (const PreparedLayer& l : layers) {
    const Rgba c = shade(l.layer, p, l.overlay.get());
    result = l.layer.blend == BlendMode::kMultiply ? multiply(c, result) : over(c, result);
  }
  return result;
}

std::vector<PreparedLayer> prepared_without_overlays(const std::vector<Layer>& layers) {
  std::vector<PreparedLayer> out;
  for (const Layer& l : layers) out.push_back({l, nullptr});
  return out;
}

}  // namespace tl
