// py_render.cpp — tensorloom.render and tensorloom.Image: a scene (and optionally a field made
// in Python) prepared and rendered by the pipeline the command runs, into memory; the image's
// colour and data channels as numpy views on that memory, and write() to every file the command
// writes, from the same pixels (pipeline/write_outputs.h), so a file written from Python is the
// command's file bit for bit.
//
// The render runs off the Python thread with the GIL released, Ctrl-C stopping it between
// tiles and progress reported on the calling thread (worker_thread.h).
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <OpenEXR/ImfThreading.h>
#include <tbb/global_control.h>
#include <tbb/info.h>

#include <fmt/core.h>
#include <optional>

#include "output/exr_reader.h"
#include "pipeline/build_info.h"
#include "pipeline/prepared_scene.h"
#include "pipeline/write_outputs.h"
#include "python/py_module.h"
#include "python/worker_thread.h"
#include "render/film.h"

namespace tl::python {
namespace {

// A render held in memory (or an EXR read back: no prepared scene, nothing to write from).
struct PyImage {
  std::shared_ptr<const PreparedScene> prepared;
  FilmBand film;
  int width = 0, height = 0;  // the full image (film.rect is the window: a crop's part)
  bool data_channels = true;
  bool trajectory_channel = false;  // the film's trajectory.id is shown (film.h)
  std::string provenance, source;
};

std::string software() {
  return "tensorloom " + this_build().version;
}

struct RenderRequest {
  SceneDesc scene;
  std::optional<PyField> field;
  int threads = 0;
  std::string cache_dir;
  bool use_cache = true;
};

// The work of one render, off the Python thread.
PyImage render_now(const RenderRequest& r, const TileProgress& progress) {
  std::optional<tbb::global_control> limit;
  if (r.threads > 0) limit.emplace(tbb::global_control::max_allowed_parallelism, r.threads);
  PipelineOptions options;
  options.cache_dir = r.cache_dir.empty() ? r.scene.output.cache_dir : r.cache_dir;
  options.use_cache = r.use_cache;
  options.cache_limit_bytes = r.scene.output.cache_limit_mb * 1e6;
  std::shared_ptr<const PreparedScene> prepared =
      r.field ? prepare_scene(r.scene, *r.field->field, r.field->given, options)
              : prepare_scene(r.scene, options);
  PyImage image;
  image.film = render_to_memory(*prepared, progress);
  image.width = prepared->settings.width, image.height = prepared->settings.height;
  image.data_channels = true;
  image.trajectory_channel = draws_trajectories(prepared->layers);
  image.provenance = render_provenance(*prepared, this_build());
  image.source = prepared->scene.path;
  image.prepared = std::move(prepared);
  return image;
}

PyImage render(const SceneSource& source, const std::optional<PyField>& field, int threads,
               const std::string& cache_dir, bool use_cache, const py::object& progress) {
  RenderRequest r{read_scene_source(source), field, threads, cache_dir, use_cache};
  PyImage image =
      run_interruptible([&](const TileProgress& p) { return render_now(r, p); }, progress);
  if (const std::string note = isotropy_note(*image.prepared); !note.empty())
    PyErr_WarnEx(PyExc_UserWarning, note.c_str(), 1);
  for (const std::string& note : image.prepared->phase_notes)  // a period the budget raised
    PyErr_WarnEx(PyExc_UserWarning, note.c_str(), 1);
  return image;
}

void write(const PyImage& image, const std::vector<std::string>& files, int threads) {
  if (!image.prepared)
    throw InputError(image.source, "write", "an image read from a file is not written again",
                     "copy the file, or render its scene (tensorloom.render(...).write)");
  py::gil_scoped_release unlocked;
  std::optional<tbb::global_control> limit;
  if (threads > 0) limit.emplace(tbb::global_control::max_allowed_parallelism, threads);
  Imf::setGlobalThreadCount(threads > 0 ? threads : tbb::info::default_concurrency());
  OutputRun run;
  run.software = software();
  run.build = this_build();
  run.rendered = &image.film;
  write_outputs(*image.prepared, files, run);
}

PyImage read_exr(const std::string& path) {
  ExrReader reader(path);
  const ExrHeader& h = reader.header();
  PyImage image;
  image.film.rect = h.window;
  image.film.pixels.resize(static_cast<std::size_t>(h.window.width()) *
                           static_cast<std::size_t>(h.window.height()));
  reader.read_band(image.film);
  image.width = h.width, image.height = h.height;
  image.data_channels = h.data_channels;
  image.trajectory_channel = !h.extra_channels.empty();
  image.provenance = h.provenance;
  image.source = path;
  return image;
}

// One member of every pixel as an H×W array (or H×W×4 for the colour), a read-only view.
template <typename T>
py::array pixel_view(const py::object& owner, std::size_t offset, int components) {
  const PyImage& image = owner.cast<const PyImage&>();
  const auto h = static_cast<py::ssize_t>(image.film.rect.height());
  const auto w = static_cast<py::ssize_t>(image.film.rect.width());
  const auto* base = reinterpret_cast<const char*>(image.film.pixels.data()) + offset;
  const auto row = static_cast<py::ssize_t>(sizeof(FilmPixel)) * w;
  std::vector<py::ssize_t> shape{h, w}, strides{row, sizeof(FilmPixel)};
  if (components > 1) shape.push_back(components), strides.push_back(sizeof(T));
  py::array a(py::dtype::of<T>(), shape, strides, reinterpret_cast<const T*>(base), owner);
  a.attr("flags").attr("writeable") = false;
  return a;
}

py::dict channels(const py::object& owner) {
  py::dict out;
  if (!owner.cast<const PyImage&>().data_channels) return out;
  for (const DataChannel& c : kDataChannels)
    out[c.name] = c.type == ChannelType::kUint ? pixel_view<uint32_t>(owner, c.offset, 1)
                                               : pixel_view<float>(owner, c.offset, 1);
  if (owner.cast<const PyImage&>().trajectory_channel)
    out["trajectory.id"] = pixel_view<uint32_t>(owner, offsetof(FilmPixel, trajectory_id), 1);
  return out;
}

void bind_image(py::module_& m) {
  py::class_<PyImage> c(m, "Image", "A render in memory: colour, data channels, write()");
  c.def_property_readonly(
      "rgba", [](const py::object& self) { return pixel_view<float>(self, 0, 4); },
      "H×W×4 float32 linear colour, premultiplied by alpha (a read-only view)");
  c.def_property_readonly("channels", &channels,
                          "The data channels by their EXR names (cell.id, tauR, lambda1, …), "
                          "each H×W (read-only views); empty without data channels");
  c.def_property_readonly(
      "size", [](const PyImage& i) { return py::make_tuple(i.width, i.height); },
      "(width, height) of the full image");
  c.def_property_readonly(
      "window",
      [](const PyImage& i) {
        const PixelRect& w = i.film.rect;
        return py::make_tuple(w.x0, w.y0, w.x1, w.y1);
      },
      "(x0, y0, x1, y1): the pixels held, the whole image or a crop");
  c.def_property_readonly(
      "provenance", [](const PyImage& i) { return i.provenance; },
      "How it was made (JSON text, as the files record it)");
  c.def_property_readonly("render_identity", [](const PyImage& i) {
    return i.prepared ? render_identity(*i.prepared) : std::string();
  });
  c.def("_write", &write, py::arg("files"), py::arg("threads") = 0);
}

}  // namespace

void bind_render(py::module_& m) {
  bind_image(m);
  m.def(
      "_render",
      [](const std::string& json, const std::string& path,
         const std::vector<std::string>& overrides, const std::optional<PyField>& field,
         int threads, const std::string& cache_dir, bool use_cache, const py::object& progress) {
        return render({json, path, overrides}, field, threads, cache_dir, use_cache, progress);
      },
      py::arg("json"), py::arg("path"), py::arg("overrides"), py::arg("field"), py::arg("threads"),
      py::arg("cache_dir"), py::arg("use_cache"), py::arg("progress"));
  m.def("read_exr", &read_exr, py::arg("path"),
        "An EXR tensorloom wrote, as an Image (colour and data channels; not writable)");
}

}  // namespace tl::python
