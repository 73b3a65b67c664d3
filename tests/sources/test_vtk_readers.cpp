// The readers on fixtures written by real VTK 9.1 (tools/make_vtk_fixtures.py): every format
// gives the same field, and that field is VTK's own vtkPointLoad — Boussinesq — so its
// eigenvalues must equal our closed form at the same points.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "common/same_field.h"
#include "core/error.h"
#include "field/eigen2.h"
#include "sources/cube_load.h"
#include "sources/plane_cut.h"
#include "sources/read_field.h"

namespace tl {
namespace {

std::string fixture(const std::string& name) {
  return std::string(TL_TEST_DATA) + "/vtk/" + name;
}

const char* kZSliceFiles[] = {
    "poly_ascii_42.vtk",
    "poly_binary_42.vtk",
    "poly_ascii_51.vtk",
    "poly_binary_51.vtk",
    "ugrid_ascii_42.vtk",
    "ugrid_binary_42.vtk",
    "ugrid_ascii_51.vtk",
    "ugrid_binary_51.vtk",
    "ascii.vtu",
    "binary.vtu",
    "binary_uint64.vtu",
    "appended_raw.vtu",
    "appended_base64.vtu",
    "zlib_binary.vtu",
    "zlib_appended_raw_uint64.vtu",
    "zlib_appended_base64.vtu",
};

// VTK's vtkPointLoad over [-1,1]^3 puts the load (P = 1, ν = 0.3) at the top-face centre.
// It mirrors y internally, which flips the sign of τxy but not the eigenvalues.
void expect_eigenvalues_match_closed_form(const TensorField2& f, double tol) {
  const CubeLoadCase c = one_point_load(1.0, 0.3);
  for (std::size_t i = 0; i < f.mesh.points.size(); ++i) {
    const Vec3 w = f.frame.to_world(f.mesh.points[i]);
    const Eigen2 ours = eigen_decompose(in_plane_part(c.stress_at(w), f.frame));
    const Eigen2 theirs = eigen_decompose(f.tensors[i]);
    const double scale = std::max(std::abs(ours.lambda1), std::abs(ours.lambda2));
    EXPECT_NEAR(theirs.lambda1, ours.lambda1, tol * scale) << "point " << i;
    EXPECT_NEAR(theirs.lambda2, ours.lambda2, tol * scale) << "point " << i;
  }
}

TEST(VtkReaders, EveryFormatGivesTheSameField) {
  const TensorField2 ref = read_tensor_field(fixture("binary.vtu"));
  ASSERT_EQ(ref.mesh.points.size(), 81u);
  ASSERT_EQ(ref.mesh.triangles.size(), 128u);
  EXPECT_EQ(ref.frame.origin.z, 0.5);
  for (const char* name : kZSliceFiles) {
    SCOPED_TRACE(name);
    const TensorField2 f = read_tensor_field(fixture(name));
    ASSERT_EQ(f.mesh.points.size(), ref.mesh.points.size());
    ASSERT_EQ(f.mesh.triangles.size(), ref.mesh.triangles.size());
    // ASCII files carry 6 significant digits, binary ones float32.
    const bool ascii = std::string(name).find("ascii") != std::string::npos;
    const double tol = ascii ? 2e-6 : 0.0;
    double max_t = 0;
    for (const SymTensor2& t : ref.tensors)
      max_t = std::max({max_t, std::abs(t.xx), std::abs(t.xy), std::abs(t.yy)});
    for (std::size_t i = 0; i < f.mesh.points.size(); ++i) {
      EXPECT_NEAR(f.mesh.points[i].x, ref.mesh.points[i].x, tol);
      EXPECT_NEAR(f.mesh.points[i].y, ref.mesh.points[i].y, tol);
      EXPECT_NEAR(f.tensors[i].xx, ref.tensors[i].xx, tol * max_t);
      EXPECT_NEAR(f.tensors[i].xy, ref.tensors[i].xy, tol * max_t);
      EXPECT_NEAR(f.tensors[i].yy, ref.tensors[i].yy, tol * max_t);
    }
    for (std::size_t t = 0; t < f.mesh.triangles.size(); ++t)
      EXPECT_EQ(f.mesh.triangles[t], ref.mesh.triangles[t]);
  }
}

TEST(VtkReaders, VtkPointLoadAgreesWithOurBoussinesq) {
  expect_eigenvalues_match_closed_form(read_tensor_field(fixture("binary.vtu")), 1e-6);
  expect_eigenvalues_match_closed_form(read_tensor_field(fixture("poly_ascii_42.vtk")), 2e-5);
}

TEST(VtkReaders, VerticalSliceUsesXZCoordinates) {
  const TensorField2 f = read_tensor_field(fixture("yslice_ascii_51.vtk"));
  EXPECT_EQ(f.frame.origin.y, 0.25);
  EXPECT_EQ(f.frame.e1.x, 1);
  EXPECT_EQ(f.frame.e2.z, 1);
  // The top row touches the load point, where VTK clamps the singularity: skip depth < 0.2.
  const CubeLoadCase c = one_point_load(1.0, 0.3);
  int compared = 0;
  for (std::size_t i = 0; i < f.mesh.points.size(); ++i) {
    const Vec3 w = f.frame.to_world(f.mesh.points[i]);
    if (w.z > 0.8) continue;
    const Eigen2 ours = eigen_decompose(in_plane_part(c.stress_at(w), f.frame));
    const Eigen2 theirs = eigen_decompose(f.tensors[i]);
    const double scale = std::max(std::abs(ours.lambda1), std::abs(ours.lambda2));
    EXPECT_NEAR(theirs.lambda1, ours.lambda1, 2e-5 * scale);
    EXPECT_NEAR(theirs.lambda2, ours.lambda2, 2e-5 * scale);
    ++compared;
  }
  EXPECT_GT(compared, 60);
}

TEST(VtkReaders, ObliquePlaneKeepsInPlaneEigenvalues) {
  // The same slice rotated in space, points and tensors together: the 2D field must have the
  // same eigenvalues at corresponding points (same order of points).
  const TensorField2 flat = read_tensor_field(fixture("binary.vtu"));
  const TensorField2 oblique = read_tensor_field(fixture("oblique.vtu"));
  ASSERT_EQ(oblique.mesh.points.size(), flat.mesh.points.size());
  for (std::size_t i = 0; i < flat.tensors.size(); ++i) {
    const Eigen2 a = eigen_decompose(flat.tensors[i]), b = eigen_decompose(oblique.tensors[i]);
    EXPECT_NEAR(a.lambda1, b.lambda1, 1e-6 * std::abs(a.lambda2));
    EXPECT_NEAR(a.lambda2, b.lambda2, 1e-6 * std::abs(a.lambda2));
  }
  // Distances between points are preserved by the plane frame.
  const Vec2 d0 = flat.mesh.points[10] - flat.mesh.points[0],
             d1 = oblique.mesh.points[10] - oblique.mesh.points[0];
  EXPECT_NEAR(length(d0), length(d1), 1e-6);
}

TEST(VtkReaders, ActiveTensorsWinOverOtherArrays) {
  // The fixtures also hold the 1-component "ImageScalars": the tensors must still be found,
  // and asking for the scalar array by name is an error about its component count.
  EXPECT_NO_THROW(read_tensor_field(fixture("poly_binary_51.vtk")));
  ReadOptions o;
  o.tensor_array = "ImageScalars";
  EXPECT_THROW(read_tensor_field(fixture("poly_binary_51.vtk"), o), InputError);
}

}  // namespace
}  // namespace tl

#include "sources/vtk_dataset.h"
#include "sources/vtk_legacy_reader.h"
#include "sources/vtu_reader.h"

namespace tl {
namespace {

std::vector<char> bytes_of(const std::string& text) {
  return {text.begin(), text.end()};
}

// Two triangles of areas 1 and ½ sharing the edge p0–p2, a 3-component (xx, yy, xy) tensor per
// cell: p1 and p3 take their own triangle's tensor, p0 and p2 the area-weighted mean
// (⅔ of the first, ⅓ of the second) — worked by hand.
constexpr const char* kCellDataLegacy = R"(# vtk DataFile Version 4.2
cell tensors
ASCII
DATASET POLYDATA
POINTS 4 float
0 0 0  2 0 0  0 1 0  -1 0 0
POLYGONS 2 8
3 0 1 2
3 0 2 3
CELL_DATA 2
FIELD FieldData 1
stress 3 2 double
3 0 0.3
1.5 6 -0.6
)";

void expect_cell_average(const TensorField2& f) {
  ASSERT_EQ(f.tensors.size(), 4u);
  const SymTensor2 first{3, 0.3, 0}, second{1.5, -0.6, 6};  // {xx, xy, yy}
  const auto near = [](const SymTensor2& a, const SymTensor2& b) {
    EXPECT_NEAR(a.xx, b.xx, 1e-12);
    EXPECT_NEAR(a.xy, b.xy, 1e-12);
    EXPECT_NEAR(a.yy, b.yy, 1e-12);
  };
  near(f.tensors[1], first);
  near(f.tensors[3], second);
  const SymTensor2 mean{2 * first.xx / 3 + second.xx / 3, 2 * first.xy / 3 + second.xy / 3,
                        2 * first.yy / 3 + second.yy / 3};
  near(f.tensors[0], mean);
  near(f.tensors[2], mean);
  ASSERT_EQ(f.notes.size(), 1u);
  EXPECT_NE(f.notes[0].find("cell array 'stress'"), std::string::npos) << f.notes[0];
}

TEST(VtkReaders, LegacyCellDataIsAveragedToThePointsByArea) {
  expect_cell_average(to_tensor_field(read_vtk_legacy(bytes_of(kCellDataLegacy), "cells.vtk"),
                                      "cells.vtk", "stress"));
  // Without --array: no TENSORS attribute, but the one cell array is named "stress".
  expect_cell_average(
      to_tensor_field(read_vtk_legacy(bytes_of(kCellDataLegacy), "cells.vtk"), "cells.vtk"));
}

// Choosing the array without --array (vtk_dataset.h, step 2), and the error listing the
// candidates when nothing says which.
TEST(VtkReaders, AStressNamedArrayIsChosenAndStrainNever) {
  const auto dataset = [](std::vector<std::pair<std::string, int>> point,
                          std::vector<std::pair<std::string, int>> cell) {
    VtkDataset ds;
    ds.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
    ds.triangles = {{0, 1, 2}};
    for (const auto& [name, c] : point)
      ds.point_arrays.push_back(
          {name, c, std::vector<double>(3 * static_cast<std::size_t>(c), 1.0)});
    for (const auto& [name, c] : cell)
      ds.cell_arrays.push_back({name, c, std::vector<double>(static_cast<std::size_t>(c), 2.0)});
    return ds;
  };
  const auto chosen = [](VtkDataset ds) {
    const TensorField2 f = to_tensor_field(std::move(ds), "f.vtu");
    return f.tensors[0].xx;  // 1: a point array, 2: a cell array
  };
  EXPECT_EQ(chosen(dataset({{"strain", 3}, {"S", 4}}, {})), 1);       // Abaqus' S
  EXPECT_EQ(chosen(dataset({{"E", 3}}, {{"cauchy_stress", 6}})), 2);  // on the cells
  EXPECT_EQ(chosen(dataset({{"Sigma", 3}}, {{"stress", 3}})), 1);     // points first
  EXPECT_EQ(chosen(dataset({{"strain", 9}, {"T", 9}}, {})), 1);       // the one 9 not strain
  // A strain alone is never taken, and neither is a stress name with a scalar's count.
  for (auto ds :
       {dataset({{"strain", 3}}, {}), dataset({{"eps", 9}}, {}), dataset({{"stress_xx", 1}}, {})}) {
    try {
      to_tensor_field(std::move(ds), "f.vtu");
      ADD_FAILURE() << "picked an array";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("no tensor array found"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("components, point data)"), std::string::npos)
          << e.what();
    }
  }
  // Two stress-named point arrays: which one is a question only the user can answer.
  try {
    to_tensor_field(dataset({{"stress", 3}, {"sigma", 3}}, {{"stress", 3}}), "f.vtu");
    ADD_FAILURE() << "picked one of two";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("several arrays are named like stress"), std::string::npos)
        << e.what();
    EXPECT_NE(std::string(e.what()).find("stress (3 components, cell data)"), std::string::npos)
        << e.what();
  }
}

TEST(VtkReaders, XmlCellDataIsAveragedToThePointsByArea) {
  const std::string vtu = R"(<?xml version="1.0"?>
<VTKFile type="UnstructuredGrid" version="1.0" byte_order="LittleEndian">
  <UnstructuredGrid>
    <Piece NumberOfPoints="4" NumberOfCells="2">
      <Points><DataArray type="Float64" NumberOfComponents="3" format="ascii">
        0 0 0  2 0 0  0 1 0  -1 0 0</DataArray></Points>
      <Cells>
        <DataArray type="Int64" Name="connectivity" format="ascii">0 1 2 0 2 3</DataArray>
        <DataArray type="Int64" Name="offsets" format="ascii">3 6</DataArray>
        <DataArray type="UInt8" Name="types" format="ascii">5 5</DataArray>
      </Cells>
      <CellData Tensors="stress">
        <DataArray type="Float64" Name="stress" NumberOfComponents="3" format="ascii">
          3 0 0.3  1.5 6 -0.6</DataArray>
      </CellData>
    </Piece>
  </UnstructuredGrid>
</VTKFile>
)";
  // Marked as the active cell tensors: found without a name.
  expect_cell_average(to_tensor_field(read_vtu(bytes_of(vtu), "cells.vtu"), "cells.vtu"));
}

// Point data wins over cell data of the same name; a cell array of the wrong length says what
// it expected.
TEST(VtkReaders, PointDataIsPreferredAndCellCountsAreChecked) {
  std::string both = kCellDataLegacy;
  both += "POINT_DATA 4\nFIELD FieldData 1\nstress 3 4 double\n1 1 0  1 1 0  1 1 0  1 1 0\n";
  const TensorField2 f =
      to_tensor_field(read_vtk_legacy(bytes_of(both), "both.vtk"), "both.vtk", "stress");
  EXPECT_EQ(f.tensors[0].xx, 1);
  EXPECT_TRUE(f.notes.empty());
  std::string short_cells = kCellDataLegacy;
  short_cells.replace(short_cells.find("CELL_DATA 2"), 11, "CELL_DATA 1");
  short_cells.replace(short_cells.find("stress 3 2 double"), 17, "stress 3 1 double");
  short_cells.replace(short_cells.find("1.5 6 -0.6\n"), 11, "");
  try {
    to_tensor_field(read_vtk_legacy(bytes_of(short_cells), "short.vtk"), "short.vtk", "stress");
    FAIL() << "a cell array with one tuple for two triangles was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("one tensor per cell"), std::string::npos) << e.what();
  }
}

// Binary (base64) arrays in either byte order, with either header word size, give the field
// of the same file in ASCII: every element size the reader swaps (1, 4 and 8 bytes) is in it.
std::string base64(const std::vector<unsigned char>& in) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  for (std::size_t i = 0; i < in.size(); i += 3) {
    const uint32_t n = (uint32_t{in[i]} << 16) |
                       (i + 1 < in.size() ? uint32_t{in[i + 1]} << 8 : 0) |
                       (i + 2 < in.size() ? uint32_t{in[i + 2]} : 0);
    out += k[(n >> 18) & 63];
    out += k[(n >> 12) & 63];
    out += i + 1 < in.size() ? k[(n >> 6) & 63] : '=';
    out += i + 2 < in.size() ? k[n & 63] : '=';
  }
  return out;
}

template <typename T>
std::string binary_array(const std::vector<T>& values, bool big_endian, bool header64) {
  std::vector<unsigned char> bytes;
  const auto put = [&](const void* p, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) bytes.push_back(b[big_endian ? n - 1 - i : i]);
  };
  const uint64_t size = values.size() * sizeof(T);
  if (header64) {
    put(&size, 8);
  } else {
    const auto size32 = static_cast<uint32_t>(size);
    put(&size32, 4);
  }
  for (const T& v : values) put(&v, sizeof(T));
  return base64(bytes);
}

std::string small_vtu(const std::string& format, bool big_endian, bool header64) {
  const std::vector<double> points = {0, 0, 0, 2, 0, 0, 0, 1, 0, -1, 0, 0};
  const std::vector<int32_t> connectivity = {0, 1, 2, 0, 2, 3};
  const std::vector<int64_t> offsets = {3, 6};
  const std::vector<uint8_t> types = {5, 5};
  const std::vector<float> stress = {3, 0, 0.25f, 1.5f, 6, -0.5f, 2, 1, 0, -1, 4, 0.125f};
  const bool ascii = format == "ascii";
  const auto array = [&](const auto& v) {
    if (!ascii) return binary_array(v, big_endian, header64);
    std::string text;
    for (const auto& x : v) text += std::to_string(static_cast<double>(x)) + " ";
    return text;
  };
  const std::string f = "format=\"" + format + "\"";
  return std::string(
             "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" ") +
         "byte_order=\"" + (big_endian ? "BigEndian" : "LittleEndian") + "\"" +
         (header64 ? " header_type=\"UInt64\"" : "") +
         ">\n<UnstructuredGrid><Piece NumberOfPoints=\"4\" NumberOfCells=\"2\">\n" +
         "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" " + f + ">" + array(points) +
         "</DataArray></Points>\n<Cells>\n" + "<DataArray type=\"Int32\" Name=\"connectivity\" " +
         f + ">" + array(connectivity) +
         "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" " + f + ">" + array(offsets) +
         "</DataArray>\n<DataArray type=\"UInt8\" Name=\"types\" " + f + ">" + array(types) +
         "</DataArray>\n</Cells>\n<PointData Tensors=\"stress\">\n" +
         "<DataArray type=\"Float32\" Name=\"stress\" NumberOfComponents=\"3\" " + f + ">" +
         array(stress) + "</DataArray>\n</PointData>\n</Piece></UnstructuredGrid>\n</VTKFile>\n";
}

TEST(VtkReaders, XmlBinaryArraysReadTheSameInEitherByteOrder) {
  const TensorField2 ascii =
      to_tensor_field(read_vtu(bytes_of(small_vtu("ascii", false, false)), "a.vtu"), "a.vtu");
  ASSERT_EQ(ascii.tensors.size(), 4u);
  EXPECT_EQ(ascii.tensors[3].xx, -1);  // the ASCII reference itself is read as written
  for (const bool big : {false, true})
    for (const bool header64 : {false, true}) {
      SCOPED_TRACE(std::string(big ? "BigEndian" : "LittleEndian") + (header64 ? ", UInt64" : ""));
      const TensorField2 f =
          to_tensor_field(read_vtu(bytes_of(small_vtu("binary", big, header64)), "b.vtu"), "b.vtu");
      testing::expect_same_field(f, ascii);
    }
}

}  // namespace
}  // namespace tl
