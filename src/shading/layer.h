// layer.h — a layer is one material of the scene: it turns a shading point into a
// premultiplied colour. Layers are composited bottom to top with `over`, each scaled by its
// opacity; a sample that misses the domain shows the film's background instead.
//
// Kinds (one file each, parameters documented at the top of the file):
//   kDebug    debug_layer.h         cell id, cell class, (s, t), η or τ_R as colours
//   kColor    scalar_color_layer.h  a scalar (λ1, λ2, τ, τ_R, det) through a colour map
//   kStripes  stripe_layer.h        stripes along one eigenvector field (Eq. 3–5)
//   kWeave    weave_layer.h         threads along both fields, over and under
//   kKnit     knit_layer.h          stockinette stitches along the major field
//   kShear    shear_layer.h         lines along the directions of maximal shear
//   kNoise    noise_layer.h         isotropic grain (degenerate cells)
//   kTopology topology_layer.h      separatrices, degenerate points, boundary points on top
//
// Common parameters of every layer:
//   opacity     "opacity"     1         scales the layer's colour and coverage
//   blend       "blend"       "over"    over: composited on what is below; multiply: tints it
//   degenerate  "degenerate"  "pattern" what the layer does in degenerate cells (no reliable
//                                       direction, §5.2): pattern (as elsewhere) | skip
//                                       (transparent there) | noise (the noise layer instead)
#pragma once

#include <string>
#include <vector>

#include "shading/color.h"
#include "shading/debug_layer.h"
#include "shading/knit_layer.h"
#include "shading/noise_layer.h"
#include "shading/scalar_color_layer.h"
#include "shading/shading_point.h"
#include "shading/shear_layer.h"
#include "shading/stripe_layer.h"
#include "shading/topology_layer.h"
#include "shading/weave_layer.h"

namespace tl {

enum class LayerKind { kDebug, kColor, kStripes, kWeave, kKnit, kShear, kNoise, kTopology };
enum class BlendMode { kOver, kMultiply };
enum class DegenerateCells { kPattern, kSkip, kNoise };

struct Layer {
  LayerKind kind = LayerKind::kDebug;
  double opacity = 1.0;
  BlendMode blend = BlendMode::kOver;
  DegenerateCells degenerate = DegenerateCells::kPattern;
  DebugLayer debug;
  ScalarColorLayer color;
  StripeLayer stripes;
  WeaveLayer weave;
  KnitLayer knit;
  ShearLayer shear;
  NoiseLayer noise;
  TopologyLayer topology;
};

Rgba shade(const Layer& layer, const ShadingPoint& p);
Rgba shade_layers(const std::vector<Layer>& layers, const ShadingPoint& p);

}  // namespace tl
