// xdmf_reader.h — XDMF 3 (.xdmf, .xmf) with its heavy data in HDF5 or inline XML, as
// FEniCSx's XDMFFile, meshio and many solvers write it.
//
// Read: a Domain's grids — Uniform grids, and Collections of them (Temporal: one grid per time
// step, its <Time Value>; Spatial: parts of one step, joined). A grid's Topology and Geometry
// are its own or come by `xi:include` from another grid of the same file (dolfinx writes
// `xpointer(/Xdmf/Domain/Grid[@GridType='Uniform'][1]/*[self::Topology or self::Geometry])`;
// the XPath subset read is absolute steps with `[@name='value']`, `[n]` and
// `*[self::A or self::B]`). Grids at the same time that share a mesh pool their attributes.
//
//   | element     | read                                                                  |
//   |-------------|-----------------------------------------------------------------------|
//   | Topology    | Triangle, Quadrilateral, Triangle_6, Quadrilateral_8/_9, Polygon,     |
//   |             | Mixed (of these; poly-vertices and -lines skipped); 3-D cells refused  |
//   | Geometry    | XYZ, XY, X_Y_Z, X_Y                                                   |
//   | Attribute   | Center Node or Cell; Scalar, Vector, Tensor (3×3 row-major), Tensor6  |
//   |             | (xx xy xz yy yz zz, reordered to VTK's), Matrix; a single Tensor or   |
//   |             | Tensor6 attribute is the active tensors                               |
//   | DataItem    | Format HDF ("file.h5:/path", relative to the .xdmf) or XML (inline),  |
//   |             | Dimensions; any number type (converted to double)                     |
// The time step is chosen as for .pvd (time_steps.h); the dataset's notes list the steps and
// the grid and attributes read. Errors name the file, the element and its line, and — when
// the file holds no attribute — the grids it does hold.
#pragma once

#include <string>
#include <vector>

#include "sources/vtk_dataset.h"

namespace tl {

VtkDataset read_xdmf(const std::vector<char>& bytes, const std::string& file,
                     const std::string& time);

}  // namespace tl
