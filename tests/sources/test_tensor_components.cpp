// Component layouts of tensor arrays (tensor_components.h), each against a tuple worked by
// hand: the defaults by count, explicit orders, the frame rule, and the errors.
#include <gtest/gtest.h>

#include <string>

#include "core/error.h"
#include "sources/tensor_components.h"
#include "sources/vtk_dataset.h"

namespace tl {
namespace {

// One triangle in the plane y = plane_y (frame x → x, z → y) or z = 0, with the same tuple at
// its three points.
VtkDataset one_triangle(std::vector<double> tuple, bool vertical = false) {
  VtkDataset ds;
  if (vertical)
    ds.points = {{0, 0.5, 0}, {1, 0.5, 0}, {0, 0.5, 1}};
  else
    ds.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  ds.triangles = {{0, 1, 2}};
  VtkArray a;
  a.name = "stress";
  a.components = static_cast<int>(tuple.size());
  for (int k = 0; k < 3; ++k) a.values.insert(a.values.end(), tuple.begin(), tuple.end());
  ds.point_arrays.push_back(a);
  return ds;
}

SymTensor2 read(std::vector<double> tuple, const std::string& components = "",
                bool vertical = false) {
  return to_tensor_field(one_triangle(std::move(tuple), vertical), "t.vtk", "stress", components)
      .tensors[0];
}

void expect_tensor(const SymTensor2& t, double xx, double xy, double yy) {
  EXPECT_NEAR(t.xx, xx, 1e-12);
  EXPECT_NEAR(t.xy, xy, 1e-12);
  EXPECT_NEAR(t.yy, yy, 1e-12);
}

TEST(TensorComponents, DefaultLayoutsByCount) {
  expect_tensor(read({1, 2, 0.5}), 1, 0.5, 2);       // xx, yy, xy
  expect_tensor(read({1, 2, 9, 0.5}), 1, 0.5, 2);    // xx, yy, zz (ignored), xy
  expect_tensor(read({1, 2, 3, 4, 5, 6}), 1, 4, 2);  // xx, yy, zz, xy, yz, xz in z = 0
  // Row-major 3×3, symmetric: its in-plane part.
  expect_tensor(read({1, 4, 6, 4, 2, 5, 6, 5, 3}), 1, 4, 2);
  const TensorField2 f = to_tensor_field(one_triangle({1, 2, 9, 0.5}), "t.vtk", "stress");
  ASSERT_EQ(f.notes.size(), 1u);
  EXPECT_NE(f.notes[0].find("xx,yy,zz,xy (in the plane; zz, out of it, ignored)"),
            std::string::npos)
      << f.notes[0];
  EXPECT_TRUE(to_tensor_field(one_triangle({1, 2, 0.5}), "t.vtk", "stress").notes.empty());
}

// Issue 30: dolfinx's VTKFile pads a 2×2 as xx xy yx yy 0 0 0 0 0. Read as a 3×3 it put yx
// as σxz and yy as σyx (principal stresses off by half and more, no warning); now it is
// recognised and read as the 2×2, with a note, and any other asymmetric 3×3 is refused.
TEST(TensorComponents, PaddedTwoByTwoIsRecognisedAndAsymmetryRefused) {
  const TensorField2 padded =
      to_tensor_field(one_triangle({3, -1, -1, 2, 0, 0, 0, 0, 0}), "t.vtu", "stress");
  for (const SymTensor2& t : padded.tensors) {
    EXPECT_EQ(t.xx, 3);
    EXPECT_EQ(t.xy, -1);
    EXPECT_EQ(t.yy, 2);
  }
  ASSERT_EQ(padded.notes.size(), 1u);
  EXPECT_NE(padded.notes[0].find("padded with five zeros"), std::string::npos) << padded.notes[0];
  try {
    to_tensor_field(one_triangle({1, 4, 6, 2, 2, 5, 6, 5, 3}), "t.vtu", "stress");
    ADD_FAILURE() << "an asymmetric 3x3 was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("not symmetric (xy = 4.000000, yx = 2.000000"),
              std::string::npos)
        << e.what();
    EXPECT_NE(e.fix().find("--components"), std::string::npos);
  }
  // Within rounding (1e-6 of the largest value) a 3×3 is symmetric: float32 writers.
  expect_tensor(read({1, 4, 0, 4 + 1e-7, 2, 0, 0, 0, 3}), 1, 4 + 0.5e-7, 2);
}

// A 4-tuple whose 2nd and 3rd values agree everywhere is a 2×2 row-major (meshio's
// "Matrix" attribute of a 2-D code), not xx, yy, zz, xy with σyy = σzz.
TEST(TensorComponents, FourValuesWithEqualMiddleAreATwoByTwo) {
  const TensorField2 f = to_tensor_field(one_triangle({1, 0.5, 0.5, 2}), "t.xdmf", "stress");
  EXPECT_EQ(f.tensors[0].xx, 1);
  EXPECT_EQ(f.tensors[0].xy, 0.5);
  EXPECT_EQ(f.tensors[0].yy, 2);
  ASSERT_EQ(f.notes.size(), 1u);
  EXPECT_NE(f.notes[0].find("2x2 row-major"), std::string::npos) << f.notes[0];
}

TEST(TensorComponents, WorldAxesAreProjectedIntoAVerticalPlane) {
  // Plane y = 0.5: in-plane axes are world x and z. σ = [[1,4,6],[4,2,5],[6,5,3]]:
  // in-plane xx = σxx = 1, yy = σzz = 3, xy = σxz = 6.
  expect_tensor(read({1, 2, 3, 4, 5, 6}, "", true), 1, 6, 3);
  // An in-plane layout stays in the plane's own frame: xx, yy, xy are the plane's axes.
  expect_tensor(read({1, 2, 0.5}, "", true), 1, 0.5, 2);
}

TEST(TensorComponents, ExplicitOrders) {
  expect_tensor(read({1, 2, 9, 0.5}, "xx,xy,yx,yy"), 1, 5.5, 0.5);  // 2×2 row-major, averaged
  expect_tensor(read({2, 1, 0.5}, "yy,xx,xy"), 1, 0.5, 2);
  expect_tensor(read({7, 1, 2, 0.5}, "_, XX, YY, XY"), 1, 0.5,
                2);                                               // case and blanks, skipped value
  expect_tensor(read({1, 2, 3, 0.5}, "xx,yy,zz,xy"), 1, 0.5, 2);  // Abaqus' 2-D S
  // Naming an out-of-plane shear switches to world axes: here y = 0.5, so the in-plane yy is zz.
  expect_tensor(read({1, 2, 3, 4, 5, 6}, "xx,yy,zz,xy,yz,xz", true), 1, 6, 3);
  EXPECT_EQ(to_string(parse_component_layout("xx,yy,xy", "f", "components")), "xx,yy,xy");
}

TEST(TensorComponents, ErrorsNameTheLayoutsAndTheFix) {
  const auto message = [](std::vector<double> tuple, const std::string& components) {
    try {
      read(std::move(tuple), components);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string five = message({1, 2, 3, 4, 5}, "");
  EXPECT_NE(five.find("this one 5"), std::string::npos) << five;
  EXPECT_NE(five.find("4 (xx,yy,zz,xy)"), std::string::npos) << five;
  EXPECT_NE(five.find("--components"), std::string::npos) << five;
  const std::string count = message({1, 2, 0.5}, "xx,yy,zz,xy");
  EXPECT_NE(count.find("has 3 components"), std::string::npos) << count;
  EXPECT_NE(message({1, 2, 0.5}, "xx,yy,xq").find("unknown component 'xq'"), std::string::npos);
  EXPECT_NE(message({1, 2, 0.5}, "xx,xx,xy").find("named twice"), std::string::npos);
  EXPECT_NE(message({1, 2, 0.5}, "xx,yy,zz").find("lacks xx, yy or xy"), std::string::npos);
}

}  // namespace
}  // namespace tl
