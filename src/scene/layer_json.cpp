#include "scene/layer_json.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "core/error.h"
#include "scene/json_values.h"

namespace tl {
namespace {

void read_weight(JsonReader& r, ScalarWeight& w) {
  read_scalar_name(r, w.scalar);
  read_range(r, w.auto_range, w.lo, w.hi);
  r.boolean("invert", w.invert);
}

}  // namespace

void read_post(JsonReader r, PostDesc& post) {
  if (r.has("blur")) {
    JsonReader b = r.object("blur");
    post.blur.emplace();
    read_weight(b, post.blur->weight);
    b.number("radius_px", post.blur->radius_px, 0, 256);
    b.finish();
  }
  if (r.has("opacity")) {
    JsonReader o = r.object("opacity");
    post.opacity.emplace();
    read_weight(o, post.opacity->weight);
    o.number("strength", post.opacity->strength, 0, 1);
    o.finish();
  }
  r.object("blur");
  r.object("opacity");
  r.finish();
}

void read_glyphs(JsonReader r, GlyphsDesc& g) {
  GlyphPlacementParams& p = g.placement;
  std::string placement = "barycentroids";
  r.string("placement", placement, {"barycentroids", "vertices", "grid", "boundary-points"});
  p.placement = placement == "barycentroids" ? GlyphPlacement::kBarycentroids
                : placement == "vertices"    ? GlyphPlacement::kVertices
                : placement == "grid"        ? GlyphPlacement::kGrid
                                             : GlyphPlacement::kBoundaryPoints;
  std::vector<double> grid;
  r.number_list("grid", grid, 2);
  if (!grid.empty()) {
    if (grid[0] < 1 || grid[1] < 1 || grid[0] > 4096 || grid[1] > 4096 ||
        grid[0] != std::floor(grid[0]) || grid[1] != std::floor(grid[1]))
      throw InputError("", r.path() + ".grid", "expected two whole numbers in [1, 4096]",
                       "e.g. [64, 64]");
    p.grid_x = static_cast<int>(grid[0]), p.grid_y = static_cast<int>(grid[1]);
  }
  r.number("scale", p.scale, 0, 1e300);
  std::string fit = "overall";
  r.string("fit", fit, {"overall", "cell"});
  p.fit_each_cell = fit == "cell";
  r.number("thickness", p.thickness, 0, 10, true);
  read_mapping(r, p.mapping);
  GlyphStyle& s = g.style;
  JsonReader c = r.object("color");
  read_scalar_color(c, s.color);
  c.finish();
  r.number("ambient", s.ambient, 0, 1);
  r.number("diffuse", s.diffuse, 0, 1);
  if (auto light = read_vec3(r, "light")) {
    if (length(*light) == 0)
      throw InputError("", r.path() + ".light", "the light direction is zero", "e.g. [-1, 1, 2]");
    s.light = *light;
  }
  r.boolean("shadows", s.shadows);
  r.number("shadow_strength", s.shadow_strength, 0, 1);
  r.number("outline", s.outline, 0, 1);
  r.finish();
}

void read_layer(JsonReader r, Layer& layer, double dpi) {
  static const std::vector<std::string> kinds = {"debug", "color", "stripes", "weave",
                                                 "knit",  "shear", "noise",   "topology"};
  std::string type;
  r.string("type", type, kinds);
  if (type.empty())
    throw InputError("", r.path() + ".type", "every layer needs a type (or a preset)",
                     "\"type\": \"stripes\" or \"debug\"");
  layer.kind = static_cast<LayerKind>(std::find(kinds.begin(), kinds.end(), type) - kinds.begin());
  r.number("opacity", layer.opacity, 0, 1);
  std::string blend = "over", degenerate = "pattern";
  r.string("blend", blend, {"over", "multiply"});
  layer.blend = blend == "over" ? BlendMode::kOver : BlendMode::kMultiply;
  r.string("degenerate", degenerate, {"pattern", "skip", "noise"});
  layer.degenerate = degenerate == "pattern" ? DegenerateCells::kPattern
                     : degenerate == "skip"  ? DegenerateCells::kSkip
                                             : DegenerateCells::kNoise;
  switch (layer.kind) {
    case LayerKind::kDebug: {
      DebugLayer& d = layer.debug;
      std::string view = "cell-id";
      r.string("view", view, {"cell-id", "class", "st", "eta", "tauR"});
      d.view = view == "cell-id" ? DebugView::kCellId
               : view == "class" ? DebugView::kClass
               : view == "st"    ? DebugView::kSt
               : view == "eta"   ? DebugView::kEta
                                 : DebugView::kTauR;
      d.map = read_color_map(r, d.map);
      r.number("eta_scale", d.eta_scale, 0, 1e300, true);
      break;
    }
    case LayerKind::kColor:
      read_scalar_color(r, layer.color);
      break;
    case LayerKind::kStripes: {
      StripeLayer& s = layer.stripes;
      std::string direction = "major";
      r.string("direction", direction, {"major", "minor"});
      s.direction = direction == "major" ? StripeDirection::kMajor : StripeDirection::kMinor;
      if (s.direction == StripeDirection::kMinor) s.color = WeaveLayer{}.minor_color;
      read_period(r, s.period_px, dpi);
      r.number("line_width", s.line_width, 0, 1, true);
      if (s.line_width >= 1)
        throw InputError("", r.path() + ".line_width", "expected a number in (0, 1), got 1", "");
      read_frequency(r, s.frequency, s.mapping);
      s.color = read_rgb(r, "color", s.color);
      s.background = read_rgba(r, "background", s.background);
      break;
    }
    case LayerKind::kWeave: {
      WeaveLayer& w = layer.weave;
      read_period(r, w.period_px, dpi);
      r.number("thread_width", w.thread_width, 0, 1, true);
      r.integer("twill", w.twill, 0, 16);
      if (w.twill == 1)
        throw InputError("", r.path() + ".twill", "expected 0 (plain) or a twill of 2 or more", "");
      read_frequency(r, w.frequency, w.mapping);
      w.major_color = read_rgb(r, "major_color", w.major_color);
      w.minor_color = read_rgb(r, "minor_color", w.minor_color);
      w.background = read_rgba(r, "background", w.background);
      break;
    }
    case LayerKind::kKnit: {
      KnitLayer& k = layer.knit;
      read_period(r, k.period_px, dpi);
      r.number("leg_angle", k.leg_angle_degrees, 0, 60);
      read_frequency(r, k.frequency, k.mapping);
      k.color = read_rgb(r, "color", k.color);
      k.background = read_rgba(r, "background", k.background);
      break;
    }
    case LayerKind::kShear: {
      ShearLayer& s = layer.shear;
      read_period(r, s.period_px, dpi);
      r.number("line_width", s.line_width, 0, 1, true);
      std::string lines = "both";
      r.string("lines", lines, {"both", "plus", "minus"});
      s.lines = lines == "both"   ? ShearLines::kBoth
                : lines == "plus" ? ShearLines::kPlus
                                  : ShearLines::kMinus;
      read_frequency(r, s.frequency, s.mapping);
      s.color = read_rgb(r, "color", s.color);
      s.background = read_rgba(r, "background", s.background);
      break;
    }
    case LayerKind::kNoise: {
      NoiseLayer& n = layer.noise;
      read_period(r, n.period_px, dpi);
      read_frequency(r, n.frequency, n.mapping);
      n.color = read_rgb(r, "color", n.color);
      n.dark = read_rgb(r, "dark", n.dark);
      r.number("contrast", n.contrast, 0, 1);
      break;
    }
    case LayerKind::kTopology: {
      TopologyLayer& t = layer.topology;
      r.boolean("separatrices", t.separatrices);
      r.boolean("refinement_lines", t.refinement_lines);
      r.boolean("domain_boundary", t.domain_boundary);
      r.number("line_width_px", t.line_width_px, 0, 1000);
      t.major_color = read_rgb(r, "major_color", t.major_color);
      t.minor_color = read_rgb(r, "minor_color", t.minor_color);
      t.refinement_color = read_rgb(r, "refinement_color", t.refinement_color);
      r.boolean("degenerate_points", t.degenerate_points);
      r.number("point_radius_px", t.point_radius_px, 0, 1000);
      t.wedge_color = read_rgb(r, "wedge_color", t.wedge_color);
      t.trisector_color = read_rgb(r, "trisector_color", t.trisector_color);
      r.boolean("boundary_points", t.boundary_points);
      r.number("boundary_point_radius_px", t.boundary_point_radius_px, 0, 1000);
      t.boundary_point_color = read_rgb(r, "boundary_point_color", t.boundary_point_color);
      break;
    }
  }
  r.finish();
}

// Replaces every {"preset": name, …} layer by the preset's object with the entry's other keys
// on top. The preset alone is validated first, so its own mistakes name its file.
// The preset named by `entry` with the entry's other keys on top.
}  // namespace tl
