#include "scene/scene_file.h"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "core/binary_io.h"
#include "core/error.h"
#include "core/json_reader.h"
#include "segmentation/params_json.h"

namespace tl {
namespace {

namespace fs = std::filesystem;

void read_builtin_field(JsonReader r, BuiltinField& b) {
  r.string("load", b.load, {"one-point", "two-point"});
  r.string("plane", b.plane);
  r.number_list("plane_origin", b.plane_origin, 3);
  r.number_list("plane_u", b.plane_u, 3);
  r.number_list("plane_v", b.plane_v, 3);
  r.string("resolution", b.resolution);
  r.number("magnitude", b.magnitude, -1e300, 1e300);
  r.number("poisson", b.poisson, -1, 0.5, true);
  r.number("half_separation", b.half_separation, 0, 1, true);
  r.number("min_depth", b.min_depth, 0, 1, true);
  r.string_list("load_at", b.load_at, {});  // "x,y,P" strings, checked when the field is built
  r.finish();
}

void read_field(JsonReader r, const std::string& scene_path, FieldDesc& f) {
  if (r.has("file") && r.has("builtin"))
    throw InputError(scene_path, r.path(), "give either \"file\" or \"builtin\", not both", "");
  r.string("file", f.file);
  r.string("array", f.array);
  read_builtin_field(r.object("builtin"), f.builtin);
  r.finish();
  if (!f.file.empty() && fs::path(f.file).is_relative())
    f.file = (fs::path(scene_path).parent_path() / f.file).lexically_normal().string();
}

void read_cells(JsonReader r, CellParams& c) {
  r.number("d_min", c.resample.d_min, 0, 1e300);
  r.number("d_max", c.resample.d_max, 0, 1e300);
  r.number("max_angle_degrees", c.resample.max_angle_degrees, 0, 90, true);
  r.number("steiner_spacing", c.steiner_spacing, 0, 1e300);
  r.number("corner_angle_degrees", c.corner_angle_degrees, 0, 180, true);
  r.finish();
}

std::optional<Vec3> read_vec3(JsonReader& r, const char* key) {
  std::vector<double> v;
  r.number_list(key, v, 3);
  if (v.empty()) return std::nullopt;
  return Vec3{v[0], v[1], v[2]};
}

void read_camera(JsonReader r, const std::string& scene_path, CameraDesc& c) {
  std::string type = "orthographic";
  r.string("type", type, {"orthographic", "perspective"});
  c.perspective = type == "perspective";
  r.number("margin", c.margin, 0, 10);
  c.eye = read_vec3(r, "eye");
  c.target = read_vec3(r, "target");
  if (auto up = read_vec3(r, "up")) c.up = *up;
  r.number("width", c.width, 0, 1e300);
  r.number("fov_degrees", c.fov_degrees, 0, 179, true);
  r.finish();
  if (length(c.up) == 0)
    throw InputError(scene_path, r.path() + ".up", "the up vector is zero", "e.g. [0, 1, 0]");
  if (c.eye && c.target && length(*c.eye - *c.target) == 0)
    throw InputError(scene_path, r.path() + ".eye", "the eye sits on the target",
                     "move the eye away from the target");
  if (c.eye && c.target && length(cross(c.up, *c.eye - *c.target)) == 0)
    throw InputError(scene_path, r.path() + ".up", "the up vector is parallel to the view",
                     "choose an up vector across the viewing direction");
}

Rgba read_rgba(JsonReader& r, const char* key, Rgba value) {
  std::vector<double> v;
  r.number_list(key, v, 4);
  if (v.empty()) return value;
  if (v[0] < 0 || v[1] < 0 || v[2] < 0 || v[3] < 0 || v[3] > 1)
    throw InputError("", r.path() + "." + key,
                     "expected linear RGBA, colour at least 0 and alpha in [0, 1]",
                     "e.g. [1, 1, 1, 1]");
  return opaque({v[0], v[1], v[2]}, v[3]);
}

void read_film(JsonReader r, FilmDesc& f) {
  r.integer("width", f.width, 1, 1 << 20);
  r.integer("height", f.height, 0, 1 << 20);
  r.integer("spp", f.spp, 1, 65536);
  int seed = 0;
  r.integer("seed", seed, 0, 2147483647);
  f.seed = static_cast<uint64_t>(seed);
  std::vector<double> crop;
  r.number_list("crop", crop, 4);
  if (!crop.empty()) {
    for (double v : crop)
      if (v != std::floor(v) || v < 0 || v > (1 << 20))
        throw InputError("", r.path() + ".crop", "expected four whole pixel numbers x0,y0,x1,y1",
                         "e.g. [0, 0, 256, 256]");
    f.crop = PixelRect{static_cast<int>(crop[0]), static_cast<int>(crop[1]),
                       static_cast<int>(crop[2]), static_cast<int>(crop[3])};
  }
  r.integer("tile", f.tile, 1, 4096);
  f.background = read_rgba(r, "background", f.background);
  r.boolean("data_channels", f.data_channels);
  r.number("dpi", f.dpi, 1, 1e5);
  std::string tracer = "packets";
  r.string("tracer", tracer, {"packets", "single"});
  f.tracer = tracer == "single" ? Tracer::kSingle : Tracer::kPackets;
  r.finish();
}

// "mapping": {a, sigma} of Eq. 2, with a > |σ|.
void read_mapping(JsonReader& r, EigenvalueMapping& mapping) {
  JsonReader m = r.object("mapping");
  m.number("a", mapping.a, -1e300, 1e300);
  m.number("sigma", mapping.sigma, -1e300, 1e300);
  m.finish();
  mapping.validate((r.path() + ".mapping").c_str());
}

void read_frequency(JsonReader& r, FrequencyMode& mode, EigenvalueMapping& mapping) {
  std::string frequency = mode == FrequencyMode::kEven ? "even" : "eigenvalue";
  r.string("frequency", frequency, {"even", "eigenvalue"});
  mode = frequency == "even" ? FrequencyMode::kEven : FrequencyMode::kEigenvalue;
  read_mapping(r, mapping);
}

// A period on screen: "period_px", or "period_mm" at the film's dpi (posters).
void read_period(JsonReader& r, double& period_px, double dpi) {
  r.number("period_px", period_px, 0.5, 1e6);
  double mm = 0;
  r.number("period_mm", mm, 0, 1e4, true);
  if (mm > 0) {
    if (r.has("period_px"))
      throw InputError("", r.path() + ".period_mm", "give period_px or period_mm, not both", "");
    period_px = std::max(0.5, mm / 25.4 * dpi);
  }
}

Rgb read_rgb(JsonReader& r, const char* key, Rgb value) {
  std::vector<double> c;
  r.number_list(key, c, 3);
  if (c.empty()) return value;
  if (c[0] < 0 || c[1] < 0 || c[2] < 0)
    throw InputError("", r.path() + "." + key, "expected linear RGB, each at least 0",
                     "e.g. [0.8, 0.1, 0.1]");
  return {c[0], c[1], c[2]};
}

ColorMap read_color_map(JsonReader& r, ColorMap value) {
  std::string name;
  r.string("map", name,
           std::vector<std::string>(std::begin(kColorMapNames), std::end(kColorMapNames)));
  if (!name.empty()) parse_color_map(name, value);
  return value;
}

// "scalar": one of the tensor scalars (left unchanged when absent).
void read_scalar_name(JsonReader& r, Scalar2& out) {
  static const std::vector<std::string> scalars = {"lambda1", "lambda2", "tau",
                                                   "tauR",    "det",     "trace"};
  std::string scalar;
  r.string("scalar", scalar, scalars);
  if (!scalar.empty())
    out = static_cast<Scalar2>(std::find(scalars.begin(), scalars.end(), scalar) - scalars.begin());
}

// "range": "auto" or [lo, hi] with lo < hi (left unchanged when absent).
void read_range(JsonReader& r, bool& auto_range, double& lo, double& hi) {
  if (!r.has("range")) return;
  std::string text;
  try {
    r.string("range", text, {"auto"});
    auto_range = true;
  } catch (const InputError&) {  // not the string "auto": it must be [lo, hi]
    std::vector<double> range;
    r.number_list("range", range, 2);
    if (range[0] >= range[1])
      throw InputError("", r.path() + ".range", "expected [lo, hi] with lo < hi, or \"auto\"", "");
    auto_range = false, lo = range[0], hi = range[1];
  }
}

// {scalar, map, range} of a colour by a scalar (scalar_color_layer.h).
void read_scalar_color(JsonReader& r, ScalarColorLayer& c) {
  read_scalar_name(r, c.scalar);
  c.map = read_color_map(r, c.map);
  read_range(r, c.auto_range, c.lo, c.hi);
}

void read_weight(JsonReader& r, ScalarWeight& w) {
  read_scalar_name(r, w.scalar);
  read_range(r, w.auto_range, w.lo, w.hi);
  r.boolean("invert", w.invert);
}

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
  r.string("placement", placement, {"barycentroids", "vertices", "grid"});
  p.placement = placement == "barycentroids" ? GlyphPlacement::kBarycentroids
                : placement == "vertices"    ? GlyphPlacement::kVertices
                                             : GlyphPlacement::kGrid;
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

nlohmann::json load_preset(const std::string& name, const std::string& scene_path,
                           const std::string& where, std::string& preset_file) {
  std::vector<std::string> known;
  for (const std::string& dir : material_search_path(scene_path)) {
    const fs::path candidate = fs::path(dir) / (name + ".json");
    if (fs::is_regular_file(candidate)) {
      preset_file = candidate.string();
      return parse_json_file(preset_file);
    }
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec))
      if (e.path().extension() == ".json") known.push_back(e.path().stem().string());
  }
  const std::string hint = closest_word(name, known);
  std::string list;
  for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
  throw InputError(scene_path, where, "no material preset \"" + name + "\"",
                   hint.empty() ? (list.empty() ? "no materials/ folder found" : "presets: " + list)
                                : "did you mean \"" + hint + "\"?");
}

// Replaces every {"preset": name, …} layer by the preset's object with the entry's other keys
// on top. The preset alone is validated first, so its own mistakes name its file.
// The preset named by `entry` with the entry's other keys on top.
nlohmann::json merged_preset(const nlohmann::json& preset, const nlohmann::json& entry) {
  nlohmann::json merged = preset;
  for (const auto& [key, value] : entry.items())
    if (key != "preset") merged[key] = value;
  return merged;
}

// Replaces every {"preset": name, …} layer by the preset's layer (or layers, for a preset that
// is a list) with the entry's other keys on top, and a "glyphs" preset likewise. A preset is
// validated alone first, so its own mistakes name its file.
void expand_presets(nlohmann::json& scene, const std::string& path) {
  if (!scene.is_object()) return;
  const auto load = [&](const nlohmann::json& entry, const std::string& where, std::string& file) {
    if (!entry["preset"].is_string())
      throw InputError(path, where, "expected a preset name (a string)", "e.g. \"stripe-major\"");
    return load_preset(entry["preset"].get<std::string>(), path, where, file);
  };
  if (scene.contains("layers") && scene["layers"].is_array()) {
    nlohmann::json expanded = nlohmann::json::array();
    const auto& layers = scene["layers"];
    for (std::size_t i = 0; i < layers.size(); ++i) {
      const auto& entry = layers[i];
      if (!entry.is_object() || !entry.contains("preset")) {
        expanded.push_back(entry);
        continue;
      }
      std::string file;
      const nlohmann::json preset = load(entry, "layers." + std::to_string(i) + ".preset", file);
      const nlohmann::json parts = preset.is_array() ? preset : nlohmann::json::array({preset});
      for (std::size_t k = 0; k < parts.size(); ++k) {
        if (!parts[k].is_object())
          throw InputError(file, preset.is_array() ? std::to_string(k) : "top level",
                           "a layer preset must be a JSON object or a list of them", "");
        Layer check;
        read_layer(JsonReader(parts[k], preset.is_array() ? std::to_string(k) : "", file), check,
                   300);
        expanded.push_back(merged_preset(parts[k], entry));
      }
    }
    scene["layers"] = expanded;
  }
  if (scene.contains("glyphs") && scene["glyphs"].is_object() &&
      scene["glyphs"].contains("preset")) {
    std::string file;
    const nlohmann::json preset = load(scene["glyphs"], "glyphs.preset", file);
    if (!preset.is_object())
      throw InputError(file, "top level", "a glyph preset must be a JSON object", "");
    GlyphsDesc check;
    read_glyphs(JsonReader(preset, "", file), check);
    scene["glyphs"] = merged_preset(preset, scene["glyphs"]);
  }
}

std::string hex64(uint64_t h) {
  static const char* digits = "0123456789abcdef";
  std::string s(16, '0');
  for (int i = 15; i >= 0; --i, h >>= 4) s[static_cast<std::size_t>(i)] = digits[h & 15];
  return s;
}

}  // namespace

std::vector<std::string> material_search_path(const std::string& scene_path) {
  std::vector<std::string> dirs;
  if (const char* env = std::getenv("TENSORLOOM_MATERIALS")) dirs.emplace_back(env);
  const fs::path scene_dir = fs::path(scene_path).parent_path();
  dirs.push_back((scene_dir / "materials").string());
  dirs.push_back((scene_dir / ".." / "materials").lexically_normal().string());
#ifdef TL_SOURCE_MATERIALS_DIR
  dirs.emplace_back(TL_SOURCE_MATERIALS_DIR);
#endif
  return dirs;
}

void apply_override(nlohmann::json& scene, const std::string& assignment) {
  try {
    (void)nlohmann::json(assignment).dump();  // throws for bytes that are not UTF-8
  } catch (const nlohmann::json::exception&) {
    throw InputError("", "--set", "the override is not valid UTF-8 text", "");
  }
  const std::size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw InputError("", "--set '" + assignment + "'", "expected key.path=value",
                     "e.g. --set film.spp=16");
  const std::string key = assignment.substr(0, eq), text = assignment.substr(eq + 1);
  nlohmann::json value = nlohmann::json::parse(text, nullptr, false);
  if (value.is_discarded()) value = text;  // not JSON: a string
  nlohmann::json* node = &scene;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = key.find('.', start);
    const std::string part = key.substr(start, dot == std::string::npos ? dot : dot - start);
    if (part.empty())
      throw InputError("", "--set '" + assignment + "'", "empty key in the path", "");
    if (node->is_array()) {
      char* end = nullptr;
      const unsigned long index = std::strtoul(part.c_str(), &end, 10);
      if (*end != '\0' || index >= node->size())
        throw InputError("", "--set '" + assignment + "'",
                         "'" + part + "' is not an index of the list (size " +
                             std::to_string(node->size()) + ")",
                         "");
      node = &(*node)[index];
    } else {
      if (node->is_null()) *node = nlohmann::json::object();
      if (!node->is_object())
        throw InputError("", "--set '" + assignment + "'", "'" + part + "' is inside a value", "");
      node = &(*node)[part];
    }
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  *node = value;
}

SceneDesc read_scene(nlohmann::json j, const std::string& path,
                     const std::vector<std::string>& overrides) {
  if (!j.is_object())
    throw InputError(path, "top level", "a scene must be a JSON object", "see scenes/default.json");
  for (const std::string& o : overrides) apply_override(j, o);
  expand_presets(j, path);
  SceneDesc s;
  s.path = path;
  const std::string canonical = j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  s.hash = hex64(fnv1a(canonical.data(), canonical.size()));
  JsonReader top(j, "", path);
  try {
    top.string("title", s.title);  // free text for people and the gallery
    top.string("description", s.description);
    read_field(top.object("field"), path, s.field);
    if (top.has("segmentation"))
      s.segmentation = read_segmentation_params(j["segmentation"], path, "segmentation");
    top.object("segmentation");  // (marks the key as known)
    read_cells(top.object("cells"), s.cells);
    read_camera(top.object("camera"), path, s.camera);
    read_film(top.object("film"), s.film);
    if (top.has("layers")) {
      const auto& layers = j["layers"];
      if (!layers.is_array())
        throw InputError(path, "layers", "expected a list of layers",
                         "e.g. [{\"type\": \"debug\"}]");
      for (std::size_t i = 0; i < layers.size(); ++i) {
        const std::string where = "layers." + std::to_string(i);
        if (!layers[i].is_object())
          throw InputError(path, where, "expected a layer object", "e.g. {\"type\": \"debug\"}");
        Layer layer;
        read_layer(JsonReader(layers[i], where, path), layer, s.film.dpi);
        s.layers.push_back(layer);
      }
    } else {
      s.layers.push_back(Layer{});  // the cell-id debug view
    }
    top.has("layers");
    if (top.has("glyphs")) {
      s.glyphs.emplace();
      read_glyphs(top.object("glyphs"), *s.glyphs);
    }
    read_post(top.object("post"), s.post);
    JsonReader out = top.object("output");
    out.string_list("files", s.output.files, {});
    out.string("compression", s.output.compression, {"none", "zip", "zips", "piz", "rle"});
    out.string("cache_dir", s.output.cache_dir);
    out.finish();
    top.finish();
  } catch (const InputError& e) {
    if (!e.file().empty()) throw;
    throw InputError(path, e.place(), e.message(), e.fix());
  }
  return s;
}

SceneDesc load_scene_file(const std::string& path, const std::vector<std::string>& overrides) {
  return read_scene(parse_json_file(path), path, overrides);
}

}  // namespace tl
