// provenance.h — how a render was made, carried by each of its files so that a user can say
// from the file alone what produced it and make it again (`tensorloom info IMAGE.exr`,
// `tensorloom render --from IMAGE.exr`): one JSON text,
//
//   {"tensorloom": {"version", "revision", "isa"},        the build
//    "scene": {"path", "hash", "resolved"},                 the scene after --set, --size, presets
//    "field": {"digest", "given"},                          what was read (points, tensors);
//                                                           "given": a field made in memory
//    "inputs": [{"file", "bytes", "fnv1a"}],                the scene file and the field's file
//    "cache": {"segmentation"}}                             the key of the cached segmentation
//
// in the EXR as the string attribute "tensorloom:provenance", in a PNG as a text chunk of that
// name. The inputs are the files the scene names (a collection's or an XDMF's companion files
// are not listed: the field's digest covers what was read from them).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "pipeline/build_info.h"
#include "pipeline/prepared_scene.h"

namespace tl {

// The provenance JSON of a render of `prepared` by `build` (keys sorted: the same render, the
// same text).
std::string render_provenance(const PreparedScene& prepared, const BuildInfo& build);

// A render recorded in a file's provenance: its scene, read again from the resolved JSON as
// if from its scene file, and what has changed since — an input file gone or different, the
// build another one — in sentences (empty: the same bits can be expected).
struct RecordedRender {
  SceneDesc scene;
  std::vector<std::string> changes;
};

// Throws InputError naming `file` when it carries no provenance (not written by tensorloom,
// or by a build before provenance), or the recorded scene no longer reads.
RecordedRender recorded_render(const std::string& file, const std::string& provenance,
                               const BuildInfo& build);

// A crop's provenance as the whole image's (tensorloom assemble): film.crop removed, the
// scene's hash that of the scene without it.
std::string without_crop(const std::string& provenance);

// An input file as the provenance lists it: its name, size and FNV-1a of its bytes (kept FNV-1a:
// older EXRs compare against it).
nlohmann::json describe_input_file(const std::string& path);

}  // namespace tl
