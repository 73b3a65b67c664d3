// grid_field.h — an n×n vertex grid over [lo, hi] sampling a tensor function, split into
// counter-clockwise triangles along one diagonal: the mesh most tests build their fields on.
#pragma once

#include <functional>

#include "field/tensor_field.h"

namespace tl::testing {

inline TensorField2 grid_field(int n, Vec2 lo, Vec2 hi, const std::function<SymTensor2(Vec2)>& f) {
  TensorField2 field;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const Vec2 p{lo.x + (hi.x - lo.x) * i / (n - 1), lo.y + (hi.y - lo.y) * j / (n - 1)};
      field.mesh.points.push_back(p);
      field.tensors.push_back(f(p));
    }
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i) {
      const uint32_t a = static_cast<uint32_t>(j * n + i), b = a + 1,
                     c = a + static_cast<uint32_t>(n), d = c + 1;
      field.mesh.triangles.push_back({a, b, d});
      field.mesh.triangles.push_back({a, d, c});
    }
  return field;
}

}  // namespace tl::testing
