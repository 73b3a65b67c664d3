// read_field.h — reads a tensor field from a file, choosing the reader by content.
//
//   | content                                  | reader                                      |
//   |------------------------------------------|---------------------------------------------|
//   | "# vtk"                                  | legacy VTK (vtk_legacy_reader.h)            |
//   | <VTKFile type="UnstructuredGrid"/"PolyData"> | .vtu / .vtp (vtu_reader.h)              |
//   | <VTKFile type="PUnstructuredGrid"/"PPolyData"> | .pvtu / .pvtp: pieces joined (pvtu_reader.h)
//   | | <VTKFile type="Collection">              | .pvd: one time step's datasets (pvd_reader.h) |
//   | <Xdmf>                                   | XDMF 3 with HDF5 or XML data (xdmf_reader.h) |
//   | NetCDF or HDF5 signature, .e/.exo/.ex2   | Exodus II (exodus_reader.h)                 |
// A solid (volume cells) is cut by `cut` first (solid_cut.h); without one it is refused, saying
// how. An HDF5 file on its own (dolfinx's .h5) is the heavy data of an XDMF file: the error names
// the .xdmf beside it. Anything else is an error naming the file. The dataset then becomes a
// field (vtk_dataset.h: the array, the layout, the plane) and is validated and repaired
// (mesh_validation.h); its notes say what was read and repaired.
#pragma once

#include <cstddef>
#include <optional>
#include <string>

#include "field/tensor_field.h"
#include "sources/solid_cut.h"

namespace tl {

struct ReadOptions {
  std::string tensor_array;  // "" = the active tensors (see vtk_dataset.h)
  std::string components;    // "" = by count; else e.g. "xx,yy,zz,xy" (tensor_components.h)
  std::size_t max_input_bytes = std::size_t{8} << 30;  // refuse larger files up front
  std::string time;  // a collection's step: "" or "last", "first", or a value (time_steps.h)
  std::optional<SolidCut> cut;  // a 3-D solid's plane cut (solid_cut.h)
};

TensorField2 read_tensor_field(const std::string& path, const ReadOptions& options = {});

}  // namespace tl
