// tensor_field.h — the field every stage reads: a triangulated planar domain with a
// symmetric 2×2 tensor per vertex, linear inside each triangle.
//
// Coordinates are 2D in the field's own plane. `frame` says where that plane sits in 3D
// (world = origin + x·e1 + y·e2), so a cut through a volume can be put back where it came
// from; tensors are expressed in the same (e1, e2) basis.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "field/tensor2.h"
#include "field/vec.h"

namespace tl {

struct TriMesh2 {
  std::vector<Vec2> points;
  std::vector<std::array<uint32_t, 3>> triangles;  // counter-clockwise after validation
};

struct PlaneFrame {
  Vec3 origin{0, 0, 0};
  Vec3 e1{1, 0, 0};
  Vec3 e2{0, 1, 0};

  Vec3 to_world(Vec2 p) const { return origin + p.x * e1 + p.y * e2; }
};

// A named list of numbers carried along with the field (written as VTK field data), e.g. the
// parameters of the generator that made it, so the field can be reproduced.
struct FieldMetadata {
  std::string name;
  std::vector<double> values;
  int components = 1;
};

struct TensorField2 {
  TriMesh2 mesh;
  std::vector<SymTensor2> tensors;  // one per mesh point
  PlaneFrame frame;
  std::string origin;  // a short description: the file it was read from, or the generator
  std::vector<FieldMetadata> metadata;
  // How the field was made from its source, for people (`tensorloom info`, the render summary),
  // e.g. "tensors from the cell array 'stress', fitted at the points (…)".
  std::vector<std::string> notes;
  std::string unit;  // the stress unit the file names ("MPa"), or empty
};

}  // namespace tl
