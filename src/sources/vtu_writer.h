// vtu_writer.h — writes a TensorField2 as a VTK XML UnstructuredGrid that ParaView opens.
//
// Layout: appended raw binary, little endian, UInt64 headers, no compression (fast, exact).
// Points are the field's 2D coordinates with z = 0, or (`world_points`: a cut of the user's
// solid, to be laid over it in ParaView) where they are in the world, on the cut's plane; the
// cut's 3D frame is kept as field data (`tensorloom.plane_frame`) together with the
// generator's parameters (the field's metadata), so the file reproduces the field exactly
// when read back either way.
// Point data: `tensor` (9 components, the active Tensors: in the points' axes, so with world
// points the in-plane tensor E·T·Eᵀ in world axes), `tensor2d` (xx, yy, xy in the plane's
// frame), `eigenvalues` (λ1, λ2), `major` (3 components, the major eigenvector in the points'
// axes, for ParaView glyphs), `tau` and `tauR` (Eq. 1 with the given A).
#pragma once

#include <string>

#include "field/tensor_field.h"

namespace tl {

struct VtuWriteOptions {
  double relative_shear_constant = 1.0;  // A of Eq. 1, for the tauR array
  bool world_points = false;             // points and tensors in the world (see above)
};

// Writes atomically (temporary name, then rename); throws InputError on failure.
void write_vtu(const TensorField2& field, const std::string& path,
               const VtuWriteOptions& options = {});

}  // namespace tl
