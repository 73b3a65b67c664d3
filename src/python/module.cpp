// module.cpp — `_tensorloom`, the compiled half of the Python package tensorloom: fields from
// numpy arrays and files, scenes as dicts, renders to numpy and to every file the command
// writes, segmentations. The package's __init__.py adds what is plain Python (meshio, the
// scene dict, Jupyter's picture).
#include "pipeline/build_info.h"
#include "python/py_module.h"

PYBIND11_MODULE(_tensorloom, m) {
  m.doc() = "tensorloom's compiled core; use the package tensorloom";
  const tl::BuildInfo build = tl::this_build();
  m.attr("__version__") = build.version;
  m.attr("revision") = build.revision;
  m.attr("isa") = build.isa;
  tl::python::bind_errors(m);
  tl::python::bind_field(m);
  tl::python::bind_scene(m);
  tl::python::bind_render(m);
  tl::python::bind_segment(m);
}
