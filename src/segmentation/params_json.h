// params_json.h — segmentation parameters to and from JSON (the `--config seg.json` file, the
// cache key and the report).
//
// {
//   "refine": {"scalars": ["tauR"], "accuracy": 0.25, "max_area": 0, "min_area": 0, "min_width": 0,
//              "max_aspect": 0,
//              "max_iterations": 8, "max_cells": 20000, "merge": true, "max_merge_rounds": 8},
//   "topology": {"trace_parabolic_rays": false, "join_distance": 0,
//                "tensorline": {"tolerance": 0, "initial_step": 0, "min_step": 0, "max_step": 0,
//                               "max_length": 0, "max_steps": 200000, "snap_radius": 0,
//                               "closing_radius": 0, "min_relative_shear": 1e-4}},
//   "degenerate": {"unstable_delta": 1e-9}
// }
// Lengths of 0 are derived from the mesh (see topology_graph.h). Unknown keys are errors. The
// field's scale (λ_ref, A) is not read here: it is the field's (the scene's "field" block, or
// --lambda-ref / --relative-shear-constant), and every threshold here is relative to it
// (segmentation_cache_key hashes it beside this JSON).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "segmentation/segmentation.h"

namespace tl {

// `path` is where the object sits in its file (e.g. "segmentation" in a scene file), for errors.
SegmentationParams read_segmentation_params(const nlohmann::json& j, const std::string& file,
                                            const std::string& path = "");
nlohmann::json to_json(const SegmentationParams& p);

}  // namespace tl
