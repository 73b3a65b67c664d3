// py_errors.cpp — the command's errors as Python exceptions: an InputError becomes
// tensorloom.Error (tensorloom.SceneError for a scene's key) with the command's message as its
// text and its parts as attributes (file, place, message, fix); an interrupt becomes
// KeyboardInterrupt. The classes are defined in Python (__init__.py), looked up when raised.
#include "core/interrupt.h"
#include "python/py_module.h"

namespace tl::python {
namespace {

void raise(const char* name, const InputError& e) {
  const py::object type = py::module_::import("tensorloom").attr(name);
  const py::object error = type(e.what(), e.file(), e.place(), e.message(), e.fix());
  PyErr_SetObject(type.ptr(), error.ptr());
}

}  // namespace

void bind_errors(py::module_&) {
  py::register_exception_translator([](std::exception_ptr thrown) {
    try {
      if (thrown) std::rethrow_exception(thrown);
    } catch (const SceneInputError& e) {
      raise("SceneError", e);
    } catch (const InputError& e) {
      raise("Error", e);
    } catch (const Interrupted&) {
      PyErr_SetNone(PyExc_KeyboardInterrupt);
    }
  });
}

}  // namespace tl::python
