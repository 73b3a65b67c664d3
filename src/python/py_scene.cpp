// py_scene.cpp — scenes from Python: a dict (as JSON text from __init__.py) or a file, read by
// the scene reader the command uses, so a scene is validated the same way with the same error
// text; its errors are tensorloom.SceneError.
#include <nlohmann/json.hpp>

#include "core/json_reader.h"
#include "python/py_module.h"
#include "scene/scene_file.h"

namespace tl::python {

SceneDesc read_scene_source(const SceneSource& source) {
  try {
    if (source.json.empty()) return load_scene_file(source.path, source.overrides);
    return read_scene(parse_json_text(source.json, source.path), source.path, source.overrides);
  } catch (const InputError& e) {
    throw SceneInputError(e);
  }
}

void bind_scene(py::module_& m) {
  m.def(
      "_resolve_scene",
      [](const std::string& json, const std::string& path,
         const std::vector<std::string>& overrides) {
        return read_scene_source({json, path, overrides}).resolved;
      },
      py::arg("json"), py::arg("path"), py::arg("overrides"),
      "The scene validated, with presets expanded and overrides applied, as JSON text");
  m.def("_material_search_path", &material_search_path, py::arg("scene_path"),
        "Where material presets are looked up, first to last");
}

}  // namespace tl::python
