// cells_io.h — cell geometry out: the cache file, the `--cells` .vtu and report additions.
//
// The .vtu holds every cell's triangles with point data `st` (2), `tensor` (9, active),
// `lambda1`, `lambda2`, `tau`, `tauR`, `cell` and `class`, and cell data `cell`; the
// barycentroids are extra VTK_VERTEX cells (cell data `kind`: 0 triangle, 1 barycentroid).
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "cells/cell_geometry.h"

namespace tl {

std::string cell_geometry_cache_key(const std::string& segmentation_key, const CellParams& params);
// The payload save_cell_geometry checksums and writes (exposed for round-trip tests).
std::string encode_cell_geometry(const CellGeometry& g);
void save_cell_geometry(const CellGeometry& g, const std::string& path, const std::string& key);
std::optional<CellGeometry> load_cell_geometry(const std::string& path, const std::string& key,
                                               std::string& why);

// The decoding step of load_cell_geometry, after the checksum (exposed for the fuzzer).
std::optional<CellGeometry> decode_cell_geometry(const std::string& payload, std::string& why);

void write_cells_vtu(const CellGeometry& g, const std::string& path,
                     double relative_shear_constant = 1.0);

// Adds `barycentroid` and `parameterization` to each cell of a segmentation report.
void add_cells_to_report(nlohmann::json& report, const CellGeometry& g);

}  // namespace tl
