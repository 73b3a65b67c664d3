#include "shading/debug_layer.h"

#include <string>

#include "core/hash.h"
#include "shading/frequency.h"

namespace tl {

Rgb cell_id_color(uint32_t cell) {
  const uint64_t h = mix64(0x5eed5eedull + cell);
  const auto channel = [&](int shift) {
    return 0.15 + 0.8 * static_cast<double>((h >> shift) & 0xffff) / 65535.0;
  };
  return {channel(0), channel(16), channel(32)};
}

Rgb cell_class_color(CellClass c) {
  static constexpr Rgb kClassColors[4] = {
      {0.35, 0.45, 0.60}, {0.20, 0.60, 0.25}, {0.90, 0.45, 0.10}, {0.55, 0.25, 0.65}};
  return kClassColors[static_cast<int>(c)];
}

Rgba shade(const DebugLayer& layer, const ShadingPoint& p) {
  switch (layer.view) {
    case DebugView::kCellId:
      return opaque(cell_id_color(p.cell));
    case DebugView::kClass:
      return opaque(cell_class_color(p.cls));
    case DebugView::kSt:
      return opaque({clamp01(p.st.x), clamp01(p.st.y), 0});
    case DebugView::kEta: {
      const Eta eta = memo_frequency(p, p.per_pixel);
      return opaque({clamp01(eta.s * layer.eta_scale), clamp01(eta.t * layer.eta_scale), 0});
    }
    case DebugView::kTauR:
      return opaque(evaluate(layer.map, p.invariants.tau_r));
  }
  return {};
}

void read_params(JsonReader& r, DebugLayer& d, const LayerReadContext&) {
  std::string view = "cell-id";
  r.string("view", view, {"cell-id", "class", "st", "eta", "tauR"});
  d.view = view == "cell-id" ? DebugView::kCellId
           : view == "class" ? DebugView::kClass
           : view == "st"    ? DebugView::kSt
           : view == "eta"   ? DebugView::kEta
                             : DebugView::kTauR;
  d.map = read_color_map(r, d.map);
  r.number("eta_scale", d.eta_scale, 0, 1e300, true);
}

}  // namespace tl
