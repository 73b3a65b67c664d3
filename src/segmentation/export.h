// export.h — the segmentation for people and other programs: a JSON report and a .vtu that
// ParaView opens.
//
// Report: {"degenerate_points": [{x, y, type, separatrices: [{angle, field, separatrix}]}],
//          "degenerate_elements": [...], "separatrices": [{field, from, points, stop}],
//          "refinement_lines": [...], "cells": [{id, class, sides: [{field, points}], area,
//          hanging_nodes, degenerate_points}], "counts": {...}, "timings": {...},
//          "quality": {alignment: {separatrices, refinement, all: {lines, length, p50_degrees,
//          p99_degrees, max_degrees, length_above_2_degrees}}, widths: {...}} (quality.h),
//          "parameters": {...}}
// .vtu: one unstructured grid holding the cells as polygons (outer boundary; holes are listed
// in the report), the lines as poly-lines and the degenerate points as vertices. Cell data:
// `kind` (0 cell, 1 boundary, 2 separatrix, 3 refinement line, 4 degenerate point), `id`
// (cell id, line id or point index), `class` (cells: 0 quad, 1 boundary, 2 degenerate,
// 3 other; points: 0 wedge, 1 trisector, 2 unstable), `field` (lines: 0 major, 1 minor),
// `area` (cells).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "segmentation/quality.h"
#include "segmentation/segmentation.h"

namespace tl {

// `quality`, when given, is reported under "quality".
nlohmann::json segmentation_report(const Segmentation& s, const SegmentationParams& params,
                                   const SegmentationQuality* quality = nullptr);
nlohmann::json quality_json(const SegmentationQuality& q);
void write_segmentation_vtu(const Segmentation& s, const std::string& path);

}  // namespace tl
