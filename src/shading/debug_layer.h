// debug_layer.h — colours that show what the pipeline produced (as Embree's tutorials do).
//
//   parameter  JSON key   default    meaning
//   view       "view"     "cell-id"  cell-id | class | st | eta | tauR
//   map        "map"      "viridis"  colour map of the tauR view (color_map.h)
//   eta_scale  "eta_scale" 64        eta view: red = η_s·eta_scale, green = η_t·eta_scale, so a
//                                    cell 64 pixels across shows as 1
//
//   cell-id  a colour hashed from the cell id (neighbours differ almost always)
//   class    quad grey-blue, boundary green, degenerate orange, other purple
//   st       red = s, green = t (the cell's unit-square parameterization)
//   eta      the per-pixel frequencies of Eq. 3, scaled as above
//   tauR     relative shear τ_R (Eq. 1) through the colour map
#pragma once

#include "shading/color.h"
#include "shading/color_map.h"
#include "shading/layer_params.h"
#include "shading/shading_point.h"

namespace tl {

enum class DebugView { kCellId, kClass, kSt, kEta, kTauR };

struct DebugLayer {
  static constexpr const char* kType = "debug";
  DebugView view = DebugView::kCellId;
  ColorMap map = ColorMap::kViridis;
  double eta_scale = 64;
};

Rgba shade(const DebugLayer& layer, const ShadingPoint& p);

// The colour of a cell id in the cell-id view.
Rgb cell_id_color(uint32_t cell);

// The one cell-class palette (class view, and the tints of `segment --png`): quad grey-blue,
// boundary green, degenerate orange, other purple.
Rgb cell_class_color(CellClass c);

// Reads the keys of the table above (\"type\" and the common keys are layer.h's).
void read_params(JsonReader& r, DebugLayer& layer, const LayerReadContext& context);

}  // namespace tl
