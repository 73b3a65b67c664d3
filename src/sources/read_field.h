// read_field.h — reads a tensor field from a file, choosing the reader by content.
//
// "# vtk" at the start → legacy VTK; "<?xml" or "<VTKFile" → VTK XML: a parallel file
// (.pvtu, PUnstructuredGrid: its pieces read and joined, pvtu_reader.h) or one piece (.vtu).
// Anything else is an error naming the file. The result is validated (mesh_validation.h).
#pragma once

#include <cstddef>
#include <string>

#include "field/tensor_field.h"

namespace tl {

struct ReadOptions {
  std::string tensor_array;  // "" = the active tensors (see vtk_dataset.h)
  std::string components;    // "" = by count; else e.g. "xx,yy,zz,xy" (tensor_components.h)
  std::size_t max_input_bytes = std::size_t{8} << 30;  // refuse larger files up front
};

TensorField2 read_tensor_field(const std::string& path, const ReadOptions& options = {});

}  // namespace tl
