// py_field.cpp — tensorloom.Field: a tensor field from numpy arrays (read by the same rules as a
// .vtu's arrays: vtk_dataset.h, tensor_components.h), from any file the command reads, or built
// in; its mesh and tensors as read-only numpy views on the field's own memory (no copy), its
// eigen-decomposition and invariants as new arrays.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <fmt/core.h>

#include "field/eigen2.h"
#include "field/field_scale.h"
#include "field/invariants.h"
#include "pipeline/prepared_scene.h"
#include "python/py_module.h"
#include "segmentation/cache.h"
#include "sources/builtin_field.h"
#include "sources/read_field.h"
#include "sources/vtk_dataset.h"

namespace tl::python {
namespace {

using Points = py::array_t<double, py::array::c_style | py::array::forcecast>;
using Triangles = py::array_t<int64_t, py::array::c_style | py::array::forcecast>;

// What the arrays are called in errors and notes.
constexpr const char* kArrays = "Field(points, triangles, tensors)";

std::vector<Vec3> points_of(const Points& points) {
  if (points.ndim() != 2 || (points.shape(1) != 2 && points.shape(1) != 3))
    throw InputError(kArrays, "points",
                     fmt::format("expected an N×2 or N×3 array, got {} dimensions", points.ndim()),
                     "give one row (x, y) or (x, y, z) per vertex");
  const auto n = static_cast<std::size_t>(points.shape(0));
  const auto columns = static_cast<std::size_t>(points.shape(1));
  std::vector<Vec3> out(n);
  const double* p = points.data();
  for (std::size_t i = 0; i < n; ++i)
    out[i] = {p[i * columns], p[i * columns + 1], columns == 3 ? p[i * columns + 2] : 0.0};
  return out;
}

std::vector<std::array<uint32_t, 3>> triangles_of(const Triangles& triangles, std::size_t points) {
  if (triangles.ndim() != 2 || triangles.shape(1) != 3)
    throw InputError(kArrays, "triangles", "expected an M×3 array of vertex indices",
                     "give one row of three point indices per triangle");
  const auto m = static_cast<std::size_t>(triangles.shape(0));
  std::vector<std::array<uint32_t, 3>> out(m);
  const int64_t* t = triangles.data();
  for (std::size_t i = 0; i < m; ++i)
    for (std::size_t k = 0; k < 3; ++k) {
      const int64_t v = t[3 * i + k];
      if (v < 0 || static_cast<std::size_t>(v) >= points)
        throw InputError(kArrays, fmt::format("triangles[{}]", i),
                         fmt::format("vertex index {} is not a point (there are {})", v, points),
                         "indices count from 0 and must be below the number of points");
      out[i][k] = static_cast<uint32_t>(v);
    }
  return out;
}

// The tensors' shape → the readers' array: 3, 4, 6 or 9 values per tuple (their default layouts)
// or a 2×2 / 3×3 matrix per tuple (row-major; a 2×2 named xx,xy,yx,yy).
VtkArray tensor_array(const py::array_t<double, py::array::c_style | py::array::forcecast>& t,
                      std::size_t tuples, bool point_data, std::string& components) {
  const bool matrix =
      t.ndim() == 3 && t.shape(1) == t.shape(2) && (t.shape(1) == 2 || t.shape(1) == 3);
  const bool flat =
      t.ndim() == 2 && (t.shape(1) == 3 || t.shape(1) == 4 || t.shape(1) == 6 || t.shape(1) == 9);
  if (!matrix && !flat)
    throw InputError(kArrays, "tensors", "expected an N×3, N×4, N×6, N×9, N×2×2 or N×3×3 array",
                     "N×3 is xx, yy, xy; N×4 xx, yy, zz, xy (docs/file-formats.md)");
  if (static_cast<std::size_t>(t.shape(0)) != tuples)
    throw InputError(kArrays, "tensors",
                     fmt::format("{} tensors for {} {}", t.shape(0), tuples,
                                 point_data ? "points" : "triangles"),
                     point_data ? "one tensor per point, or point_data=False for one per triangle"
                                : "one tensor per triangle, or point_data=True for one per point");
  VtkArray a;
  a.name = "tensors";
  a.components = matrix ? static_cast<int>(t.shape(1) * t.shape(2)) : static_cast<int>(t.shape(1));
  if (matrix && t.shape(1) == 2) components = "xx,xy,yx,yy";
  a.values.assign(t.data(), t.data() + t.size());
  return a;
}

PyField field_from_arrays(
    const Points& points, const Triangles& triangles,
    const py::array_t<double, py::array::c_style | py::array::forcecast>& tensors, bool point_data,
    const std::string& unit) {
  VtkDataset d;
  d.points = points_of(points);
  d.triangles = triangles_of(triangles, d.points.size());
  d.cells = d.triangles.size();
  std::string components;
  VtkArray a = tensor_array(tensors, point_data ? d.points.size() : d.triangles.size(), point_data,
                            components);
  (point_data ? d.point_arrays : d.cell_arrays).push_back(std::move(a));
  TensorField2 f = to_tensor_field(std::move(d), kArrays, "tensors", components);
  f.origin = "arrays from Python";
  if (!unit.empty()) f.unit = unit;
  return {std::make_shared<const TensorField2>(std::move(f)), "arrays from Python"};
}

PyField field_read(const std::string& path, const std::string& array, const std::string& components,
                   const std::string& time, const std::vector<double>& cut_origin,
                   const std::vector<double>& cut_normal, const std::vector<double>& cut_up) {
  ReadOptions o;
  o.tensor_array = array, o.components = components, o.time = time;
  if (cut_origin.size() == 3 && cut_normal.size() == 3)
    o.cut = SolidCut{{cut_origin[0], cut_origin[1], cut_origin[2]},
                     {cut_normal[0], cut_normal[1], cut_normal[2]},
                     cut_up.size() == 3 ? Vec3{cut_up[0], cut_up[1], cut_up[2]} : Vec3{0, 0, 0}};
  else if (!cut_origin.empty() || !cut_normal.empty() || !cut_up.empty())
    throw InputError(path, "cut", "a cut is an origin and a normal of three numbers each",
                     "cut=dict(origin=(0, 0, 0.5), normal=(0, 0, 1)), up optional");
  TensorField2 f = read_tensor_field(path, o);
  return {std::make_shared<const TensorField2>(std::move(f)),
          fmt::format("read in Python from {}", path)};
}

// `json`: the scene's "field" object, {"builtin": {...}}, so that its keys are checked (and
// named in errors) as a scene's are.
PyField field_builtin(const std::string& json) {
  const SceneDesc scene = read_scene_source({"{\"field\": " + json + "}", "Field.builtin", {}});
  TensorField2 f = make_builtin_field(scene.field.builtin);
  return {std::make_shared<const TensorField2>(std::move(f)),
          fmt::format("built in Python: {}", json)};
}

// A read-only view of `count` rows of the field's memory, kept alive by `owner`.
template <typename T>
py::array view(const py::object& owner, const T* data, std::vector<py::ssize_t> shape,
               std::vector<py::ssize_t> strides) {
  py::array a(py::dtype::of<T>(), std::move(shape), std::move(strides), data, owner);
  a.attr("flags").attr("writeable") = false;
  return a;
}

const TensorField2& of(const py::object& self) {
  return *self.cast<const PyField&>().field;
}

py::array_t<double> eigenvalues(const PyField& f) {
  const auto n = static_cast<py::ssize_t>(f.field->tensors.size());
  py::array_t<double> out({n, py::ssize_t{2}});
  auto o = out.mutable_unchecked<2>();
  for (py::ssize_t i = 0; i < n; ++i) {
    const Eigen2 e = eigen_decompose(f.field->tensors[static_cast<std::size_t>(i)]);
    o(i, 0) = e.lambda1, o(i, 1) = e.lambda2;
  }
  return out;
}

py::array_t<double> eigenvectors(const PyField& f) {
  const auto n = static_cast<py::ssize_t>(f.field->tensors.size());
  py::array_t<double> out({n, py::ssize_t{2}, py::ssize_t{2}});
  auto o = out.mutable_unchecked<3>();
  for (py::ssize_t i = 0; i < n; ++i) {
    const Eigen2 e = eigen_decompose(f.field->tensors[static_cast<std::size_t>(i)]);
    o(i, 0, 0) = e.major.x, o(i, 0, 1) = e.major.y, o(i, 1, 0) = e.minor.x, o(i, 1, 1) = e.minor.y;
  }
  return out;
}

// τ (relative = false) or τ_R with the field's A (Eq. 1) per point.
py::array_t<double> shear(const PyField& f, bool relative) {
  const double A = resolve_field_scale(*f.field, FieldScaleParams{}).relative_shear_constant;
  const auto n = static_cast<py::ssize_t>(f.field->tensors.size());
  py::array_t<double> out(n);
  auto o = out.mutable_unchecked<1>();
  for (py::ssize_t i = 0; i < n; ++i) {
    const Invariants v =
        compute_invariants(eigen_decompose(f.field->tensors[static_cast<std::size_t>(i)]), A);
    o(i) = relative ? v.tau_r : v.tau;
  }
  return out;
}

void bind_field_views(py::class_<PyField>& c) {
  c.def_property_readonly(
      "points",
      [](const py::object& self) {
        const auto& p = of(self).mesh.points;
        return view(self, &p.data()->x, {static_cast<py::ssize_t>(p.size()), 2},
                    {sizeof(Vec2), sizeof(double)});
      },
      "N×2 vertex coordinates in the field's plane (a read-only view)");
  c.def_property_readonly(
      "triangles",
      [](const py::object& self) {
        const auto& t = of(self).mesh.triangles;
        return view(self, t.data()->data(), {static_cast<py::ssize_t>(t.size()), 3},
                    {sizeof(t[0]), sizeof(uint32_t)});
      },
      "M×3 vertex indices, counter-clockwise (a read-only view)");
  c.def_property_readonly(
      "tensors",
      [](const py::object& self) {
        // SymTensor2 is (xx, xy, yy): strides (24, 8, 8) read it as the symmetric 2×2 matrix.
        const auto& t = of(self).tensors;
        return view(self, &t.data()->xx, {static_cast<py::ssize_t>(t.size()), 2, 2},
                    {sizeof(SymTensor2), sizeof(double), sizeof(double)});
      },
      "N×2×2 stress tensors at the points, in the plane's frame (a read-only view)");
}

}  // namespace

void bind_field(py::module_& m) {
  py::class_<PyField> c(m, "Field", "A 2-D symmetric tensor field on a triangulated plane");
  c.def(py::init(&field_from_arrays), py::arg("points"), py::arg("triangles"), py::arg("tensors"),
        py::arg("point_data") = true, py::arg("unit") = "",
        "From numpy arrays: N×2 or N×3 points (a 3-D plane's points are mapped into it), M×3 "
        "triangles, tensors N×3 (xx, yy, xy), N×4 (xx, yy, zz, xy), N×6 (VTK's order), N×9, "
        "N×2×2 or N×3×3, one per point, or one per triangle with point_data=False");
  c.def_static("_read", &field_read, py::arg("path"), py::arg("array"), py::arg("components"),
               py::arg("time"), py::arg("cut_origin"), py::arg("cut_normal"), py::arg("cut_up"));
  c.def_static("_builtin", &field_builtin, py::arg("json"));
  bind_field_views(c);
  c.def_property_readonly("eigenvalues", &eigenvalues, "N×2: λ1 ≥ λ2 per point");
  c.def_property_readonly("eigenvectors", &eigenvectors,
                          "N×2×2: [i, 0] the major, [i, 1] the minor unit eigenvector");
  c.def_property_readonly(
      "tau", [](const PyField& f) { return shear(f, false); }, "τ = λ1 − λ2 per point (Eq. 1)");
  c.def_property_readonly(
      "tau_r", [](const PyField& f) { return shear(f, true); },
      "τ_R per point (Eq. 1) with the field's A (relative_shear_constant)");
  c.def_property_readonly(
      "lambda_ref",
      [](const PyField& f) { return resolve_field_scale(*f.field, FieldScaleParams{}).lambda_ref; },
      "The field's stress level λ_ref (field_scale.h: its 95th percentile of |λ|)");
  c.def_property_readonly(
      "relative_shear_constant",
      [](const PyField& f) {
        return resolve_field_scale(*f.field, FieldScaleParams{}).relative_shear_constant;
      },
      "A of Eq. 1 as a scene's \"auto\" resolves it");
  c.def_property_readonly(
      "notes", [](const PyField& f) { return f.field->notes; },
      "What reading the field did (layouts, fits, repairs)");
  c.def_property_readonly("unit", [](const PyField& f) { return f.field->unit; });
  c.def_property_readonly("origin", [](const PyField& f) { return f.field->origin; });
  c.def_property_readonly(
      "digest",
      [](const PyField& f) { return fmt::format("{:016x}", digest_field(*f.field).hash); },
      "The hash of points, triangles and tensors the cache keys are made of");
  c.def("__repr__", [](const PyField& f) {
    return fmt::format("<tensorloom.Field {}: {} points, {} triangles>", f.field->origin,
                       f.field->mesh.points.size(), f.field->mesh.triangles.size());
  });
}

}  // namespace tl::python
