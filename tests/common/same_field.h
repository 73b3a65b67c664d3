// same_field.h — two fields are the same, vertex by vertex, bit for bit: what a reader must give
// for a file that holds a field exactly (a round trip, the same arrays in another encoding).
#pragma once

#include <gtest/gtest.h>

#include "field/tensor_field.h"

namespace tl::testing {

inline void expect_same_field(const TensorField2& got, const TensorField2& want) {
  ASSERT_EQ(got.mesh.points.size(), want.mesh.points.size());
  ASSERT_EQ(got.tensors.size(), want.tensors.size());
  EXPECT_EQ(got.mesh.triangles, want.mesh.triangles);
  for (std::size_t i = 0; i < want.mesh.points.size(); ++i) {
    EXPECT_EQ(got.mesh.points[i].x, want.mesh.points[i].x) << "vertex " << i;
    EXPECT_EQ(got.mesh.points[i].y, want.mesh.points[i].y) << "vertex " << i;
    EXPECT_EQ(got.tensors[i].xx, want.tensors[i].xx) << "vertex " << i;
    EXPECT_EQ(got.tensors[i].xy, want.tensors[i].xy) << "vertex " << i;
    EXPECT_EQ(got.tensors[i].yy, want.tensors[i].yy) << "vertex " << i;
  }
}

}  // namespace tl::testing
