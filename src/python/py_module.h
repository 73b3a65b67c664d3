// py_module.h — the parts of the Python module (`_tensorloom`, wrapped by the package
// tensorloom/__init__.py) and what they share. Each bind_* adds one part's classes and
// functions; docs/python.md is the user's view.
#pragma once

#include <pybind11/pybind11.h>
// In every part alike: the containers' conversions must be the same in each (pybind11's rule).
#include <pybind11/stl.h>

#include <memory>
#include <string>
#include <vector>

#include "core/error.h"
#include "field/tensor_field.h"
#include "scene/scene_desc.h"

namespace tl::python {

namespace py = pybind11;

void bind_errors(py::module_& m);
void bind_field(py::module_& m);
void bind_scene(py::module_& m);
void bind_render(py::module_& m);
void bind_segment(py::module_& m);

// An error in a scene given from Python (a dict or a path): raised as tensorloom.SceneError,
// whose `key` is the place (the key path); every other InputError is tensorloom.Error.
class SceneInputError : public InputError {
 public:
  explicit SceneInputError(const InputError& e) : InputError(e) {}
};

// A field as Python holds it: immutable and shared (a render copies it into its preparation).
struct PyField {
  std::shared_ptr<const TensorField2> field;
  // What made it, for renders' provenance (PreparedScene::field_given).
  std::string given;
};

// The scene a render or a check reads: JSON text with the path that anchors its relative paths
// (and names it in errors), or a scene file's path; `overrides` are "key.path=value" (--set).
struct SceneSource {
  std::string json;  // empty: read the file at `path`
  std::string path;
  std::vector<std::string> overrides;
};
SceneDesc read_scene_source(const SceneSource& source);

}  // namespace tl::python
