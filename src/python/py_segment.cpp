// py_segment.cpp — tensorloom.segment: the segmentation and cell geometry of a field through
// the command's cached stages (pipeline/stage_cache.h: the same cache folder and keys as
// `tensorloom segment` and `render`), returned as the report `tensorloom segment --json`
// writes (JSON text; __init__.py turns its points into numpy) and each cell's outer polygon.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <tbb/global_control.h>

#include <filesystem>
#include <optional>
#include <utility>

#include "cells/cells_io.h"
#include "core/json_reader.h"
#include "pipeline/cache_folder.h"
#include "pipeline/stage_cache.h"
#include "python/py_module.h"
#include "python/worker_thread.h"
#include "segmentation/export.h"
#include "segmentation/params_json.h"
#include "segmentation/quality.h"

namespace tl::python {
namespace {

struct SegmentRequest {
  std::string params_json;  // the segmentation parameters (params_json.h), "{}" for defaults
  std::optional<double> lambda_ref, relative_shear_constant;
  int threads = 0;
  std::string cache_dir;
  bool use_cache = true;
};

py::tuple segment(const PyField& f, const SegmentRequest& r) {
  SegmentationParams params;
  try {
    params = read_segmentation_params(parse_json_text(r.params_json, "segment()"), "segment()");
  } catch (const InputError& e) {
    throw SceneInputError(e);
  }
  params.scale.lambda_ref = r.lambda_ref;
  params.scale.relative_shear_constant = r.relative_shear_constant;
  const TensorField2& field = *f.field;
  PipelineOptions options;
  options.cache_dir = r.cache_dir;
  options.use_cache = r.use_cache;
  using Result = std::pair<std::string, std::vector<std::vector<Vec2>>>;
  const auto work = [&](const TileProgress&) {
    std::optional<tbb::global_control> limit;
    if (r.threads > 0) limit.emplace(tbb::global_control::max_allowed_parallelism, r.threads);
    const auto run_start = std::filesystem::file_time_type::clock::now();
    CachedStages stages = prepare_segmentation(field, params, options);
    prepare_cells(stages, field, CellParams{}, options);
    if (options.use_cache) trim_cache(cache_folder(options), options.cache_limit_bytes, run_start);
    const Segmentation& seg = *stages.segmentation;
    const SegmentationQuality quality = measure_segmentation_quality(field, seg);
    nlohmann::json j = segmentation_report(seg, params, &quality);
    add_cells_to_report(j, *stages.cells);
    j["from_cache"] = stages.segmentation_from_cache;
    Result result{j.dump(), {}};
    for (const Cell& c : seg.cells) result.second.push_back(cell_polygon(seg, c));
    return result;
  };
  const auto [report, polygons] = run_interruptible(work, py::none());
  py::list outlines;
  for (const std::vector<Vec2>& p : polygons) {
    py::array_t<double> a({static_cast<py::ssize_t>(p.size()), py::ssize_t{2}});
    auto o = a.mutable_unchecked<2>();
    for (std::size_t i = 0; i < p.size(); ++i)
      o(static_cast<py::ssize_t>(i), 0) = p[i].x, o(static_cast<py::ssize_t>(i), 1) = p[i].y;
    outlines.append(a);
  }
  return py::make_tuple(report, outlines);
}

}  // namespace

void bind_segment(py::module_& m) {
  m.def(
      "_segment",
      [](const PyField& f, const std::string& params_json, std::optional<double> lambda_ref,
         std::optional<double> relative_shear_constant, int threads, const std::string& cache_dir,
         bool use_cache) {
        return segment(
            f, {params_json, lambda_ref, relative_shear_constant, threads, cache_dir, use_cache});
      },
      py::arg("field"), py::arg("params_json"), py::arg("lambda_ref"),
      py::arg("relative_shear_constant"), py::arg("threads"), py::arg("cache_dir"),
      py::arg("use_cache"));
}

}  // namespace tl::python
