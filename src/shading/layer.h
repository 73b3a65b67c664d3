// layer.h — a layer is one material of the scene: it turns a shading point into a
// premultiplied colour. Layers are composited bottom to top with `over`, each scaled by its
// opacity; a sample that misses the domain shows the film's background instead.
//
// Kinds (one file each, parameters documented at the top of the file):
//   kDebug    debug_layer.h   cell id, cell class, (s, t), η or τ_R as colours
//   kStripes  stripe_layer.h  stripes along one eigenvector field at constant screen width
#pragma once

#include <string>
#include <vector>

#include "shading/color.h"
#include "shading/debug_layer.h"
#include "shading/shading_point.h"
#include "shading/stripe_layer.h"

namespace tl {

enum class LayerKind { kDebug, kStripes };

struct Layer {
  LayerKind kind = LayerKind::kDebug;
  double opacity = 1.0;
  DebugLayer debug;
  StripeLayer stripes;
};

Rgba shade(const Layer& layer, const ShadingPoint& p);
Rgba shade_layers(const std::vector<Layer>& layers, const ShadingPoint& p);

}  // namespace tl
