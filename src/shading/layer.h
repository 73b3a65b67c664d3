// layer.h — a layer is one material of the scene: it turns a shading point into a
// premultiplied colour. Layers are composited bottom to top with `over`, each scaled by its
// opacity; a sample that misses the domain shows the film's background instead.
//
// Kinds (one file each: the parameter table at the top, the struct with its "type" name kType,
// read_params for its keys and shade for its colour; registered by one entry in LayerKind):
//   DebugLayer        "debug"     debug_layer.h         cell id, cell class, (s, t), η or τ_R
//   ScalarColorLayer  "color"     scalar_color_layer.h  a scalar through a colour map
//   StripeLayer       "stripes"   stripe_layer.h        stripes along one eigenvector field
//                                                       (Eq. 3–5)
//   WeaveLayer        "weave"     weave_layer.h         threads along both fields, over/under
//   KnitLayer         "knit"      knit_layer.h          stockinette stitches, major field
//   ShearLayer        "shear"     shear_layer.h         lines along the maximal shear
//   NoiseLayer        "noise"     noise_layer.h         isotropic grain (degenerate cells)
//   TopologyLayer     "topology"  topology_layer.h      separatrices, degenerate points on top
//   TrajectoryLayer   "trajectories" trajectory_layer.h principal stress trajectories (line art)
//
// Common parameters of every layer:
//   opacity     "opacity"     1         scales the layer's colour and coverage
//   blend       "blend"       "over"    over: composited on what is below; multiply: tints it
//   degenerate  "degenerate"  "pattern" what the layer does in degenerate cells (no reliable
//                                       direction, §5.2): pattern (as elsewhere) | skip
//                                       (transparent there) | noise (the noise layer instead)
#pragma once

#include <array>
#include <memory>
#include <string>
#include <variant>
#include <vector>

#include "shading/color.h"
#include "shading/debug_layer.h"
#include "shading/knit_layer.h"
#include "shading/layer_params.h"
#include "shading/noise_layer.h"
#include "shading/scalar_color_layer.h"
#include "shading/shading_batch.h"
#include "shading/shading_point.h"
#include "shading/shear_layer.h"
#include "shading/stripe_layer.h"
#include "shading/topology_layer.h"
#include "shading/trajectory_layer.h"
#include "shading/weave_layer.h"

namespace tl {

// The registry of layer kinds: a new kind is its own file plus one entry here.
using LayerKind = std::variant<DebugLayer, ScalarColorLayer, StripeLayer, WeaveLayer, KnitLayer,
                               ShearLayer, NoiseLayer, TopologyLayer, TrajectoryLayer>;

enum class BlendMode { kOver, kMultiply };
enum class DegenerateCells { kPattern, kSkip, kNoise };

struct Layer {
  LayerKind kind;  // which pattern, with its own parameters
  double opacity = 1.0;
  BlendMode blend = BlendMode::kOver;
  DegenerateCells degenerate = DegenerateCells::kPattern;
};

// A layer as the renderer uses it: a copy of the description (colour ranges resolved) and what
// the pipeline computed for it (the topology overlay's indexed marks, the trajectories' runs;
// null for other kinds).
struct PreparedLayer {
  Layer layer;
  std::shared_ptr<const TopologyGeometry> overlay;
  std::shared_ptr<const TrajectoryGeometry> trajectories;
};

// What a layer asks of the scene's global phases: the stripe period (pixels) of the minor [0]
// and the major [1] field's, 0 where it uses none (cell coordinates, or a kind without a
// pattern), and its pattern scale (Eq. 3 or Eq. 5 with its mapping).
struct GlobalPhaseUse {
  std::array<double, 2> period_px{0, 0};
  PatternScale scale;
};
GlobalPhaseUse global_phase_use(const Layer& layer);

// Sets the field's stress level λ_ref (field_scale.h) in the layer's eigenvalue mapping, if it
// has one (Eq. 2 then maps λ / λ_ref).
void set_field_scale(Layer& layer, double lambda_ref);

// Sets a pattern's period_px from its period_domain (a fraction of the domain's width), for a
// film on which the domain is `domain_width_px` pixels wide; a period in pixels or on paper is
// left as it is.
void set_film_scale(Layer& layer, double domain_width_px);

// The "type" names of every kind, in LayerKind order.
const std::vector<std::string>& layer_type_names();
// Sets `kind` to the kind named `type` (one of layer_type_names()) and reads its keys.
void read_layer_kind(const std::string& type, JsonReader& r, LayerKind& kind,
                     const LayerReadContext& context);

Rgba shade(const PreparedLayer& layer, const ShadingPoint& p);
Rgba shade_layers(const std::vector<PreparedLayer>& layers, const ShadingPoint& p);
// The same for every sample of a batch: lane i of `out` is shade_layers(layers, point_at(b, i)).
// A kind with a vector kernel (a shade(kind, ShadingBatch, LaneColors) overload: stripes,
// colour) shades all lanes at once; the others shade lane by lane on the scalar shading point.
void shade_layers(const std::vector<PreparedLayer>& layers, const ShadingBatch& batch,
                  LaneColors& out);

// Where the layers read the cell parameterization's rates per pixel (the (s, t) derivatives and
// η of Eq. 3): patterns over cell coordinates and the debug views everywhere; stripes over a
// global phase only where the sample has no phase (outside the field's mesh, or no phase
// solved for their field); colour, topology and trajectory layers nowhere. A colour-only
// render (no data channels) computes them only there.
enum class CellRates { kNowhere, kWhereNoPhase, kEverywhere };
CellRates cell_rates_read(const std::vector<PreparedLayer>& layers, bool has_phase_minor,
                          bool has_phase_major);

// Whether any layer reads a sample's pixel size on the plane (ShadingPoint::pixel_world: the
// level of global stripes, the patterns' filters, the widths of topology and trajectory lines).
// Colour layers do not: a colour-only render whose layers are all colour layers, over no phase
// and with no line art on the plane (cross glyphs), skips the plane hits' ray differentials
// (pixel_world and the rates stay 0).
bool pixel_size_read(const std::vector<PreparedLayer>& layers);

// Whether any layer draws trajectories (the film's trajectory.id is then meaningful).
bool draws_trajectories(const std::vector<PreparedLayer>& layers);

// The trajectory drawn at a point (the topmost trajectories layer's line covering half the
// pixel there: its index among that layer's trajectories), else kNoLine; the film's
// trajectory.id.
uint32_t trajectory_at(const std::vector<PreparedLayer>& layers, Vec2 position, double pixel_world);

// Layers without computed state (tests and benchmarks that need no overlay).
std::vector<PreparedLayer> prepared_without_overlays(const std::vector<Layer>& layers);

}  // namespace tl
