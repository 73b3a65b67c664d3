#include "scene/scene_file.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "core/binary_io.h"
#include "core/error.h"
#include "core/input_file.h"
#include "core/json_reader.h"
#include "scene/json_values.h"
#include "scene/layer_json.h"
#include "scene/print_size.h"
#include "segmentation/params_json.h"

namespace tl {
namespace {

namespace fs = std::filesystem;

void read_builtin_field(JsonReader r, BuiltinField& b) {
  r.string("load", b.load, {"one-point", "two-point", "cantilever"});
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
  r.string_or_string_map("components", f.components);
  r.string_or_number("time", f.time);
  if (r.has("cut")) {
    JsonReader cut = r.object("cut");
    cut.number_list("origin", f.cut_origin, 3);
    cut.number_list("normal", f.cut_normal, 3);
    cut.number_list("up", f.cut_up, 3);
    cut.finish();
    if (f.cut_origin.empty() || f.cut_normal.empty())
      throw InputError(scene_path, r.path() + ".cut", "a cut needs both \"origin\" and \"normal\"",
                       "e.g. {\"origin\": [0, 0, 0.5], \"normal\": [0, 0, 1]}");
  }
  r.string("unit", f.unit);
  r.string("length_unit", f.length_unit);
  read_builtin_field(r.object("builtin"), f.builtin);
  r.number_or_auto("lambda_ref", f.scale.lambda_ref, 0, 1e300, true);
  r.number_or_auto("relative_shear_constant", f.scale.relative_shear_constant, 0, 1e300, true);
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

void read_film(JsonReader r, const std::string& scene_path, FilmDesc& f) {
  PrintRequest print;
  if (r.has("width")) r.integer("width", print.width.emplace(), 1, 1 << 20);
  if (r.has("height")) r.integer("height", print.height.emplace(), 0, 1 << 20);
  if (r.has("dpi")) r.number("dpi", print.dpi.emplace(), 1, 1e5);
  std::vector<double> size_mm;
  r.number_list("size_mm", size_mm, 2);
  if (!size_mm.empty()) {
    if (size_mm[0] <= 0 || size_mm[1] < 0 || size_mm[0] > 1e5 || size_mm[1] > 1e5)
      throw InputError(scene_path, r.path() + ".size_mm",
                       "expected [width, height] in millimetres, width > 0, height >= 0",
                       "e.g. [178, 0] (height from the camera's aspect)");
    print.size_mm = {size_mm[0], size_mm[1]};
  }
  const auto& presets = print_presets();
  r.string("print", print.preset, std::vector<std::string>(presets.begin(), presets.end()));
  const PrintResolution resolved = resolve_print_size(print, scene_path, r.path());
  f.width = resolved.width, f.height = resolved.height, f.dpi = resolved.dpi;
  f.size_mm = print.size_mm;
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
  r.number("phase_memory_mb", f.phase_memory_mb, 1, 1e8);
  f.background = read_rgba(r, "background", f.background);
  r.boolean("data_channels", f.data_channels);
  std::vector<std::string> scalars;
  r.string_list("scalar_channels", scalars, scalar_names());
  for (const std::string& name : scalars) {
    Scalar s;
    parse_scalar(name, s);
    if (is_data_channel(name))
      throw InputError("", r.path() + ".scalar_channels",
                       "'" + name + "' is a data channel already", "leave it out of the list");
    if (std::find(f.scalar_channels.begin(), f.scalar_channels.end(), s) == f.scalar_channels.end())
      f.scalar_channels.push_back(s);
  }
  if (!f.scalar_channels.empty() && !f.data_channels)
    throw InputError("", r.path() + ".scalar_channels",
                     "scalar channels are data channels, and data_channels is false",
                     "set \"data_channels\": true, or leave scalar_channels out");
  std::string tracer = "packets";
  r.string("tracer", tracer, {"packets", "single"});
  f.tracer = tracer == "single" ? Tracer::kSingle : Tracer::kPackets;
  std::string kernels = "avx2";
  r.string("embree_kernels", kernels, {"avx2", "native"});
  f.embree_kernels = kernels == "native" ? EmbreeKernels::kNative : EmbreeKernels::kAvx2;
  r.finish();
}

void read_annotations(JsonReader r, AnnotationsDesc& a) {
  std::string placement = kAnnotationPlacements[0];
  r.string(
      "placement", placement,
      std::vector<std::string>(std::begin(kAnnotationPlacements), std::end(kAnnotationPlacements)));
  for (std::size_t i = 0; i < std::size(kAnnotationPlacements); ++i)
    if (placement == kAnnotationPlacements[i]) a.placement = static_cast<AnnotationPlacement>(i);
  r.number("font_pt", a.font_pt, 2, 200);
  r.boolean("color_bars", a.color_bars);
  std::optional<bool> scale_bar;
  r.boolean_or_auto("scale_bar", scale_bar);
  a.scale_bar = !scale_bar ? Choice::kAuto : *scale_bar ? Choice::kOn : Choice::kOff;
  r.boolean("topology_legend", a.topology_legend);
  r.boolean("glyph_legend", a.glyph_legend);
  r.number("line_width_pt", a.line_width_pt, 0, 100, true);
  r.finish();
}

nlohmann::json load_preset(const std::string& name, const std::string& scene_path,
                           const std::string& where, std::string& preset_file) {
  // A name, not a path: no folders, no "..", nothing a file system could refuse.
  const bool plain =
      !name.empty() && name.size() <= 100 && std::all_of(name.begin(), name.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_';
      });
  if (!plain)
    throw InputError(scene_path, where,
                     "a preset name is letters, digits, '-' and '_' (at most 100)",
                     "e.g. \"stripe-major\"");
  std::vector<std::string> known;
  for (const std::string& dir : material_search_path(scene_path)) {
    const fs::path candidate = fs::path(dir) / (name + ".json");
    std::error_code exists_error;
    if (fs::is_regular_file(candidate, exists_error)) {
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
  nlohmann::json value = parse_json_value_or_text(text, "--set '" + key + "'");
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
  s.resolved = canonical;
  nlohmann::json whole = j;
  if (whole.contains("film") && whole["film"].is_object()) whole["film"].erase("crop");
  const std::string whole_text =
      whole.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  s.image_hash = hex64(fnv1a(whole_text.data(), whole_text.size()));
  JsonReader top(j, "", path);
  try {
    top.string("title", s.title);  // free text for people and the gallery
    top.string("description", s.description);
    top.string("look_for", s.look_for);  // one line: what a reader should see (the gallery)
    read_field(top.object("field"), path, s.field);
    top.accept("segmentation");  // read here from the JSON itself
    if (top.has("segmentation"))
      s.segmentation = read_segmentation_params(j["segmentation"], path, "segmentation");
    read_cells(top.object("cells"), s.cells);
    read_camera(top.object("camera"), path, s.camera);
    read_film(top.object("film"), path, s.film);
    top.accept("layers");  // read here from the JSON itself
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
    if (top.has("glyphs")) {
      s.glyphs.emplace();
      read_glyphs(top.object("glyphs"), *s.glyphs);
    }
    read_post(top.object("post"), s.post);
    if (top.has("annotations"))
      read_annotations(top.object("annotations"), s.annotations.emplace());
    JsonReader out = top.object("output");
    out.string_list("files", s.output.files, {});
    out.string("compression", s.output.compression, {"none", "zip", "zips", "piz", "rle"});
    out.string("cache_dir", s.output.cache_dir);
    out.number("cache_limit_mb", s.output.cache_limit_mb, 1, 1e9);
    out.boolean("annotations_in_exr", s.output.annotations_in_exr);
    out.finish();
    if (s.output.annotations_in_exr && (!s.annotations || is_margin(s.annotations->placement)))
      throw InputError(path, "output.annotations_in_exr",
                       s.annotations ? "an EXR holds the render only: margins do not fit in it"
                                     : "the scene has no annotations to burn in",
                       s.annotations ? "use an inside-* placement (annotations.placement)"
                                     : "add \"annotations\": {\"placement\": \"inside-top-left\"}");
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

bool looks_like_scene_file(const std::string& path) {
  require_regular_file(path);  // a FIFO would block the open below
  if (fs::path(path).extension() == ".json") return true;
  std::ifstream in(path, std::ios::binary);
  char c = 0;
  while (in.get(c))
    if (c != ' ' && c != '\n' && c != '\r' && c != '\t') return c == '{';
  return false;
}

SceneDesc scene_for_field_file(const std::string& path, const std::vector<std::string>& overrides) {
  const std::string stem = fs::path(path).stem().string();
  nlohmann::json scene = {{"title", fs::path(path).filename().string()},
                          {"field", {{"file", fs::absolute(path).lexically_normal().string()}}},
                          {"layers",
                           {{{"preset", "relative-shear"}},
                            {{"preset", "stripe-major"}, {"background", {0, 0, 0, 0}}}}},
                          {"output", {{"files", {stem + ".exr", stem + ".png"}}}}};
  return read_scene(std::move(scene), path, overrides);
}

}  // namespace tl
