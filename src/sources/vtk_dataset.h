// vtk_dataset.h — what the VTK readers hand over, and how it becomes a TensorField2.
//
// The readers (legacy .vtk, XML .vtu and the pieces of a .pvtu) fill a VtkDataset: 3D points,
// triangles (quads, quadratic cells and convex polygons split by vtk_cells.h, vertices and lines
// skipped, any other cell rejected with its index and type), and the point, cell and field arrays
// as doubles. `to_tensor_field` then
//   1. finds the plane of the points: an axis plane keeps world axes (z=c → (x, y),
//      y=c → (x, z), x=c → (y, z)); any other plane gets a best-fit frame; points off the
//      plane by more than 1e-6 of the extent are an error;
//   2. joins a stress given as one scalar array per component (named_components.h), then
//      picks the tensor array: the one named by the caller (a point array, else a cell array),
//      else the active tensors (legacy TENSORS, XML Tensors="...": points, then cells), else
//      the one array with 3, 4, 6 or 9 components whose name says stress ("stress", "sigma",
//      "cauchy_stress", "S", any name holding stress or sigma; points before cells), else the
//      only 9-component array — never an array named like strain; else an error listing every
//      array with its components and whether it is point or cell data; a cell array (one tensor
//      per triangle: element averages, as most 2D FEM post-processors write) is fitted at the
//      points by linear least squares over the cells around each (exact for a linear field,
//      where ParaView's mean of the cells is not; vtk_dataset.cpp), and the notes say so;
//   3. reads each tuple in the layout its component count implies or the caller names
//      (tensor_components.h: 3 xx,yy,xy and 4 xx,yy,zz,xy in the plane's frame; 6 VTK's
//      symmetric order and 9 row-major in world axes, projected into the plane: Eᵀ·T·E);
//   4. validates the mesh (see mesh_validation.h).
// A file written by tensorloom (points in z = 0, field data `tensorloom.plane_frame`) gets
// its original frame back, so a write/read round trip is exact.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "field/tensor_field.h"

namespace tl {

struct VtkArray {
  std::string name;
  int components = 1;
  std::vector<double> values;  // tuples × components
};

struct VtkDataset {
  std::vector<Vec3> points;
  std::vector<std::array<uint32_t, 3>> triangles;
  // The cell each triangle came from (vtk_cells.h splits quads and quadratic cells), and how
  // many cells the file has (cell data holds one tuple each) and how many were skipped
  // (vertices, lines). Empty triangle_cell: triangle i is cell i.
  std::vector<uint32_t> triangle_cell;
  std::size_t cells = 0, skipped_cells = 0;
  // A solid's cells, kept for a plane cut (solid_cut.h): by their corners, as the linear VTK
  // type (tetrahedron 10, voxel 11, hexahedron 12, wedge 13, pyramid 14).
  struct SolidCell {
    std::array<uint32_t, 8> v{};
    uint32_t cell = 0;  // the file's cell number (for cell data)
    uint8_t type = 0;
  };
  std::vector<SolidCell> solids;
  std::vector<VtkArray> point_arrays;
  std::vector<VtkArray> cell_arrays;  // one tuple per cell, in the file's cell order
  std::vector<VtkArray> field_arrays;
  std::string active_tensors;       // name of the active point tensor array, or empty
  std::string active_cell_tensors;  // name of the active cell tensor array, or empty
  std::vector<std::string> notes;   // what the reader did that a user should know
  std::string unit;                 // the stress unit, from a string field array "unit"
  // The plane the points lie in when it is known (a solid's cut, solid_cut.h): its frame is
  // the field's, and a 3-D tensor's part out of it is reported. Unset: found from the points.
  std::optional<PlaneFrame> plane;
};

TensorField2 to_tensor_field(VtkDataset dataset, const std::string& file,
                             std::string tensor_array = "", std::string components = "");

// VTK cell type number → its name, for error messages ("VTK_QUAD (9)").
std::string vtk_cell_type_name(int type);

}  // namespace tl
