// vtu_reader.h — reads VTK XML UnstructuredGrid (.vtu) and PolyData (.vtp) files into a
// VtkDataset.
//
// Supported: DataArray format "ascii", "binary" (inline base64) and "appended" (AppendedData
// encoding "raw" or "base64"); `compressor="vtkZLibDataCompressor"` (zlib blocks);
// header_type UInt32 or UInt64; byte_order LittleEndian or BigEndian; all numeric types
// Int8…UInt64, Float32, Float64; several Pieces (merged); PointData with Tensors="name";
// FieldData arrays. Cells: those vtk_cells.h splits; a .vtp's Polys (polygons) and Strips
// (triangle strips), its Verts and Lines skipped and counted, cell data numbered in VTK's order
// (verts, lines, polys, strips).
// Errors name the file, the element (and its line) and what was expected and found.
#pragma once

#include <string>
#include <vector>

#include "sources/vtk_dataset.h"

namespace tl {

VtkDataset read_vtu(const std::vector<char>& bytes, const std::string& file);

}  // namespace tl
