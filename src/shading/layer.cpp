#include "shading/layer.h"

#include <algorithm>
#include <optional>
#include <type_traits>
#include <utility>

#include "shading/lanes.h"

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

Rgba shade_kind(const PreparedLayer& l, const ShadingPoint& p) {
  return std::visit(
      [&](const auto& k) -> Rgba {
        using K = std::decay_t<decltype(k)>;
        if constexpr (std::is_same_v<K, TopologyLayer>)
          return shade(k, l.overlay.get(), p);
        else if constexpr (std::is_same_v<K, TrajectoryLayer>)
          return shade(k, l.trajectories.get(), p);
        else
          return shade(k, p);
      },
      l.layer.kind);
}

// Runs the vector kernel of the layer's kind over the batch, if the kind has one.
bool shade_kind(const LayerKind& kind, const ShadingBatch& b, LaneColors& out) {
  return std::visit(
      [&](const auto& k) {
        if constexpr (requires { shade(k, b, out); }) {
          shade(k, b, out);
          return true;
        } else {
          return false;
        }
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

void set_film_scale(Layer& layer, double domain_width_px) {
  std::visit(
      [&](auto& k) {
        if constexpr (requires { k.scale.period_domain; })
          if (k.scale.period_domain > 0)
            k.scale.period_px = std::max(0.5, k.scale.period_domain * domain_width_px);
      },
      layer.kind);
}

Rgba shade(const PreparedLayer& prepared, const ShadingPoint& p) {
  const Layer& layer = prepared.layer;
  if (p.cls == CellClass::kDegenerate && layer.degenerate != DegenerateCells::kPattern) {
    if (layer.degenerate == DegenerateCells::kSkip) return {};
    static const NoiseLayer kDegenerateNoise;  // the default grain (§5.2)
    const NoiseLayer* own = std::get_if<NoiseLayer>(&layer.kind);
    return layer.opacity * shade(own ? *own : kDegenerateNoise, p);
  }
  return layer.opacity * shade_kind(prepared, p);
}

Rgba shade_layers(const std::vector<PreparedLayer>& layers, const ShadingPoint& p) {
  Rgba result;  // transparent: an empty layer list shows the background
  for (const PreparedLayer& l : layers) {
    const Rgba c = shade(l, p);
    result = l.layer.blend == BlendMode::kMultiply ? multiply(c, result) : over(c, result);
  }
  return result;
}

void shade_layers(const std::vector<PreparedLayer>& layers, const ShadingBatch& b,
                  LaneColors& out) {
  // The scalar shading points of the lanes that need them, each built once for all layers.
  std::array<std::optional<ShadingPoint>, kBatchLanes> points;
  const auto point = [&](std::size_t i) -> const ShadingPoint& {
    if (!points[i]) points[i] = point_at(b, static_cast<int>(i));
    return *points[i];
  };
  const auto count = static_cast<std::size_t>(b.count);
  Lanes r(0.0), g(0.0), bl(0.0), a(0.0);  // transparent, as the scalar shade_layers starts
  for (const PreparedLayer& l : layers) {
    LaneColors c;
    if (shade_kind(l.layer.kind, b, c)) {
      const double opacity = l.layer.opacity;
      store(opacity * load(c.r), c.r), store(opacity * load(c.g), c.g);
      store(opacity * load(c.b), c.b), store(opacity * load(c.a), c.a);
      // Degenerate cells the layer skips or fills with noise: shade(Layer, …) decides, per lane.
      if (l.layer.degenerate != DegenerateCells::kPattern)
        for (std::size_t i = 0; i < count; ++i)
          if (b.cls[i] == CellClass::kDegenerate) {
            const Rgba one = shade(l, point(i));
            c.r[i] = one.r, c.g[i] = one.g, c.b[i] = one.b, c.a[i] = one.a;
          }
    } else {
      for (std::size_t i = 0; i < count; ++i) {
        const Rgba one = shade(l, point(i));
        c.r[i] = one.r, c.g[i] = one.g, c.b[i] = one.b, c.a[i] = one.a;
      }
    }
    const Lanes tr = load(c.r), tg = load(c.g), tb = load(c.b), ta = load(c.a);
    const Lanes k = 1.0 - ta;
    if (l.layer.blend == BlendMode::kMultiply) {  // multiply(c, result), color.h
      r = r * (k + tr), g = g * (k + tg), bl = bl * (k + tb);
    } else {  // over(c, result)
      r = tr + k * r, g = tg + k * g, bl = tb + k * bl, a = ta + k * a;
    }
  }
  store(r, out.r), store(g, out.g), store(bl, out.b), store(a, out.a);
}

CellRates cell_rates_read(const std::vector<PreparedLayer>& layers, bool has_phase_minor,
                          bool has_phase_major) {
  CellRates most = CellRates::kNowhere;
  for (const PreparedLayer& l : layers) {
    const LayerKind& k = l.layer.kind;
    CellRates here = CellRates::kEverywhere;
    if (std::holds_alternative<ScalarColorLayer>(k) || std::holds_alternative<TopologyLayer>(k) ||
        std::holds_alternative<TrajectoryLayer>(k))
      here = CellRates::kNowhere;
    if (const auto* s = std::get_if<StripeLayer>(&k);
        s && s->coordinates == PatternCoordinates::kGlobal &&
        (s->direction == StripeDirection::kMajor ? has_phase_major : has_phase_minor))
      here = CellRates::kWhereNoPhase;  // stripe_layer.cpp reads η of the cell only there
    most = std::max(most, here);
  }
  return most;
}

bool pixel_size_read(const std::vector<PreparedLayer>& layers) {
  return std::any_of(layers.begin(), layers.end(), [](const PreparedLayer& l) {
    return !std::holds_alternative<ScalarColorLayer>(l.layer.kind);
  });
}

bool draws_trajectories(const std::vector<PreparedLayer>& layers) {
  return std::any_of(layers.begin(), layers.end(),
                     [](const PreparedLayer& l) { return l.trajectories != nullptr; });
}

uint32_t trajectory_at(const std::vector<PreparedLayer>& layers, Vec2 position,
                       double pixel_world) {
  for (auto l = layers.rbegin(); l != layers.rend(); ++l)
    if (l->trajectories) {
      const uint32_t id = line_art_line_at(l->trajectories->art, position, pixel_world);
      if (id != kNoLine) return id;
    }
  return kNoLine;
}

std::vector<PreparedLayer> prepared_without_overlays(const std::vector<Layer>& layers) {
  std::vector<PreparedLayer> out;
  for (const Layer& l : layers) out.push_back({l, nullptr, nullptr});
  return out;
}

}  // namespace tl
