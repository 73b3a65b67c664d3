// vtu_writer.h — writes a TensorField2 as a VTK XML UnstructuredGrid that ParaView opens.
//
// Layout: appended raw binary, little endian, UInt64 headers, no compression (fast, exact).
// Points are the field's 2D coordinates with z = 0; the cut's 3D frame is kept as field data
// (`tensorloom.plane_frame`) together with the generator's parameters (the field's metadata),
// so the file reproduces the field exactly when read back.
// Point data: `tensor` (9 components, the active Tensors), `tensor2d` (xx, yy, xy),
// `eigenvalues` (λ1, λ2), `major` (3 components, the major eigenvector, for ParaView glyphs),
// `tau` and `tauR` (Eq. 1 with the given A).
#pragma once

#include <string>

#include "field/tensor_field.h"

namespace tl {

struct VtuWriteOptions {
  double relative_shear_constant = 1.0;  // A of Eq. 1, for the tauR array
};

// Writes atomically (temporary name, then rename); throws InputError on failure.
void write_vtu(const TensorField2& field, const std::string& path,
               const VtuWriteOptions& options = {});

}  // namespace tl
