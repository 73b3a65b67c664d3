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
  std::string fit = "shrink";
  r.string("fit", fit, {"scale", "shrink", "overall", "cell", "clip"});
  p.fit = fit == "cell"                         ? GlyphFit::kCell
          : fit == "clip"                       ? GlyphFit::kClip
          : fit == "shrink" || fit == "overall" ? GlyphFit::kShrink
                                                : GlyphFit::kScale;
  r.number("thickness", p.thickness, 0, 10, true);
  std::string radii = "eq2";
  r.string("radii", radii, {"eq2", "eigenvalues"});
  p.eigenvalue_radii = radii == "eigenvalues";
  r.boolean("unit_circle", p.unit_circle);
  std::string shape = "ellipsoid";
  r.string("shape", shape, {"ellipsoid", "superquadric", "cross"});
  p.shape = shape == "superquadric" ? GlyphShape::kSuperquadric
            : shape == "cross"      ? GlyphShape::kCross
                                    : GlyphShape::kEllipsoid;
  if (p.shape == GlyphShape::kCross) {
    if (r.has("radii") && !p.eigenvalue_radii)
      throw InputError("", r.path() + ".radii",
                       "cross glyphs are sized by the eigenvalues (a bar of half-length "
                       "scale·|λ|/λref), not by Eq. 2",
                       "leave \"radii\" out, or use a shape of ellipsoid or superquadric");
    p.eigenvalue_radii = true;
  }
  r.number("sharpness", p.sharpness, 0, 10, true);
  read_mapping(r, p.mapping);
  GlyphStyle& s = g.style;
  JsonReader c = r.object("color");
  read_params(c, s.color, LayerReadContext{});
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
  for (const char* key : {"line_width_px", "tension_color", "compression_color"})
    if (r.has(key) && p.shape != GlyphShape::kCross)
      throw InputError("", r.path() + "." + key, "is a key of cross glyphs",
                       "add \"shape\": \"cross\", or leave it out");
  r.number("line_width_px", s.cross.line_width_px, 0, 1000, true);
  s.cross.tension_color = read_rgb(r, "tension_color", s.cross.tension_color);
  s.cross.compression_color = read_rgb(r, "compression_color", s.cross.compression_color);
  r.finish();
}

void read_layer(JsonReader r, Layer& layer, double dpi) {
  std::string type;
  r.string("type", type, layer_type_names());
  if (type.empty())
    throw InputError("", r.path() + ".type", "every layer needs a type (or a preset)",
                     "\"type\": \"stripes\" or \"debug\"");
  r.number("opacity", layer.opacity, 0, 1);
  std::string blend = "over", degenerate = "pattern";
  r.string("blend", blend, {"over", "multiply"});
  layer.blend = blend == "over" ? BlendMode::kOver : BlendMode::kMultiply;
  r.string("degenerate", degenerate, {"pattern", "skip", "noise"});
  layer.degenerate = degenerate == "pattern" ? DegenerateCells::kPattern
                     : degenerate == "skip"  ? DegenerateCells::kSkip
                                             : DegenerateCells::kNoise;
  read_layer_kind(type, r, layer.kind, LayerReadContext{dpi});
  r.finish();
}
}  // namespace tl
