#include "sources/cantilever.h"

#include <string>

#include "core/error.h"
#include "sources/grid_mesh.h"

namespace tl {

SymTensor2 Cantilever::stress_at(Vec2 p) const {
  const double I = inertia();
  return {load * (length - p.x) * p.y / I, -load * (0.25 * depth * depth - p.y * p.y) / (2 * I),
          0.0};
}

TensorField2 sample_cantilever(const Cantilever& beam, int nx, int ny) {
  constexpr int kMaxResolution = 16385;
  if (nx < 2 || ny < 2 || nx > kMaxResolution || ny > kMaxResolution)
    throw InputError("", "--resolution",
                     "the grid needs 2 to " + std::to_string(kMaxResolution) +
                         " vertices per side, got " + std::to_string(nx) + " × " +
                         std::to_string(ny),
                     "choose e.g. 257 (257 × 27 on the 10:1 beam)");
  TensorField2 field;
  field.origin = "cantilever under an end load (closed form)";
  field.metadata = {{"tensorloom.cantilever", {beam.length, beam.depth, beam.load}, 3}};
  field.mesh.points.reserve(static_cast<std::size_t>(nx) * ny);
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      // The last row and column hit the far edge exactly, not by accumulated rounding.
      const double x = i == nx - 1 ? beam.length : i * beam.length / (nx - 1);
      const double y =
          j == ny - 1 ? 0.5 * beam.depth : -0.5 * beam.depth + j * beam.depth / (ny - 1);
      field.mesh.points.push_back({x, y});
      field.tensors.push_back(beam.stress_at({x, y}));
    }
  add_grid_triangles(field.mesh, nx, ny);
  return field;
}

}  // namespace tl
