// scene_file.h — reads and validates a scene file (scene_desc.h has the format).
//
//   SceneDesc s = load_scene_file("scenes/default.json", {"film.spp=16", "layers.0.view=st"});
//
// Every error names the file, the key path and what was expected, e.g.
//   scenes/a.json:film.spp: expected a positive integer in [1, 65536], got -4
//   scenes/a.json:layers.1.colour: unknown key. Fix: did you mean "color"
// Overrides ("key.path=value", the `--set` option) are applied to the JSON before validation,
// so they are checked like the file; a value that parses as JSON is taken as such, anything
// else as a string (film.width=800, camera.type=perspective, film.crop=[0,0,64,64]).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "scene/scene_desc.h"

namespace tl {

SceneDesc load_scene_file(const std::string& path, const std::vector<std::string>& overrides = {});

// A field file (.vtu, .pvd, .xdmf, …) where a scene is expected: the figure of the README's
// "your own file" — relative shear beneath the major stripes — written to STEM.exr and STEM.png
// in the current folder. A path ending in .json, or a file starting with '{', is a scene.
bool looks_like_scene_file(const std::string& path);
SceneDesc scene_for_field_file(const std::string& path, const std::vector<std::string>& overrides);

// The same from JSON already in memory; `path` names it in errors and anchors relative paths.
SceneDesc read_scene(nlohmann::json scene, const std::string& path,
                     const std::vector<std::string>& overrides = {});

// Applies one "key.path=value" override (throws InputError for a malformed one).
void apply_override(nlohmann::json& scene, const std::string& assignment);

// Where material presets are looked up: $TENSORLOOM_MATERIALS, materials/ beside the scene
// file and one folder up, then the source tree's materials/.
std::vector<std::string> material_search_path(const std::string& scene_path);

}  // namespace tl
