// vtk_legacy_reader.h — reads legacy VTK files (.vtk) into a VtkDataset.
//
// Supported: ASCII and BINARY (big-endian, as VTK writes it); DATASET POLYDATA (triangle
// POLYGONS) and UNSTRUCTURED_GRID (VTK_TRIANGLE cells, or 3-vertex VTK_POLYGON cells); the
// classic cell layout up to version 4.2 (`CELLS n size` then counts and ids) and the
// version 5.1 layout of VTK 9 (`CELLS n_offsets n_ids` then OFFSETS and CONNECTIVITY arrays,
// 64-bit ids); POINTS and attributes in any numeric type; POINT_DATA attributes SCALARS,
// VECTORS, NORMALS, TENSORS, TENSORS6, TEXTURE_COORDINATES, COLOR_SCALARS and FIELD arrays;
// CELL_DATA and METADATA blocks are read past.
// Rejected with an error naming the line (ASCII) or byte (BINARY): other datasets, vertex,
// line or strip cells, non-triangle cells, counts that do not match, truncated data.
#pragma once

#include <string>
#include <vector>

#include "sources/vtk_dataset.h"

namespace tl {

VtkDataset read_vtk_legacy(const std::vector<char>& bytes, const std::string& file);

}  // namespace tl
