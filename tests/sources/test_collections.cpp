// Collections and the formats beside VTK's, on small files worked by hand (the real writers'
// files are in test_writer_fixtures.cpp): time-step choice, .pvd parts and errors, XDMF with
// inline XML data (Mixed topology, Tensor6, a mesh by xi:include, a solid refused), a .vtp of
// polygons and strips, and stress components given as separate arrays.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.h"
#include "sources/named_components.h"
#include "sources/read_field.h"
#include "sources/time_steps.h"

namespace tl {
namespace {

namespace fs = std::filesystem;

struct TempDir {
  fs::path dir = fs::temp_directory_path() / ("tensorloom-coll-" + std::to_string(::getpid()));
  TempDir() { fs::create_directories(dir); }
  ~TempDir() { fs::remove_all(dir); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(dir / name) << text;
    return (dir / name).string();
  }
};

std::string error_of(const std::string& path, const ReadOptions& o = {}) {
  try {
    read_tensor_field(path, o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

TEST(TimeSteps, LastByDefaultFirstOrAValue) {
  const std::vector<double> t = {0, 0.5, 1};
  EXPECT_EQ(pick_time_step(t, "", "f"), 2u);
  EXPECT_EQ(pick_time_step(t, "last", "f"), 2u);
  EXPECT_EQ(pick_time_step(t, "first", "f"), 0u);
  EXPECT_EQ(pick_time_step(t, "0.5", "f"), 1u);
  EXPECT_EQ(pick_time_step(t, "0.5000000000001", "f"), 1u);  // within 1e-9 of the span
  EXPECT_THROW(pick_time_step(t, "0.7", "f"), InputError);
  EXPECT_THROW(pick_time_step(t, "soon", "f"), InputError);
  EXPECT_EQ(time_step_note(t, 2, ""),
            "3 time steps (0, 0.5, 1): read t = 1 (the last; choose another with --time)");
}

// A unit right triangle as a .vtu with the constant tensor (a, 0, 1) in point array "stress".
std::string triangle_vtu(double a, double x0 = 0) {
  const std::string t = std::to_string(a) + " 0 1 ";
  return R"(<VTKFile type="UnstructuredGrid"><UnstructuredGrid><Piece NumberOfPoints="3" NumberOfCells="1">
<Points><DataArray type="Float64" NumberOfComponents="3" format="ascii">)" +
         std::to_string(x0) + " 0 0 " + std::to_string(x0 + 1) + " 0 0 " + std::to_string(x0) +
         R"( 1 0</DataArray></Points>
<Cells><DataArray type="Int32" Name="connectivity" format="ascii">0 1 2</DataArray>
<DataArray type="Int32" Name="offsets" format="ascii">3</DataArray>
<DataArray type="UInt8" Name="types" format="ascii">5</DataArray></Cells>
<PointData><DataArray type="Float64" Name="stress" NumberOfComponents="3" format="ascii">)" +
         t + t + t + R"(</DataArray></PointData></Piece></UnstructuredGrid></VTKFile>)";
}

TEST(Pvd, StepsByTimePartsJoinedAndMissingFilesNamed) {
  TempDir d;
  d.write("a.vtu", triangle_vtu(2));
  d.write("b0.vtu", triangle_vtu(3));
  d.write("b1.vtu", triangle_vtu(3, 1));
  // Written out of order: the steps go by time; t = 2 has two parts.
  const std::string pvd = d.write("run.pvd", R"(<?xml version="1.0"?>
<VTKFile type="Collection" version="0.1"><Collection>
  <DataSet timestep="2" part="1" file="b1.vtu"/>
  <DataSet timestep="1" part="0" file="a.vtu"/>
  <DataSet timestep="2" part="0" file="b0.vtu"/>
</Collection></VTKFile>)");
  const TensorField2 last = read_tensor_field(pvd);
  EXPECT_EQ(last.mesh.triangles.size(), 2u);
  EXPECT_EQ(last.tensors[0].xx, 3);
  ReadOptions one;
  one.time = "1";
  EXPECT_EQ(read_tensor_field(pvd, one).tensors[0].xx, 2);
  // Single quotes are XML too.
  const std::string quoted = d.write("quoted.pvd",
                                     "<VTKFile type='Collection'><Collection>"
                                     "<DataSet timestep='1' file='a.vtu'/>"
                                     "</Collection></VTKFile>");
  EXPECT_EQ(read_tensor_field(quoted).tensors[0].xx, 2);
  fs::remove(d.dir / "b1.vtu");
  EXPECT_NE(error_of(pvd).find("b1.vtu"), std::string::npos) << error_of(pvd);
  const std::string self = d.write("self.pvd", R"(<VTKFile type="Collection"><Collection>
  <DataSet timestep="0" file="self.pvd"/></Collection></VTKFile>)");
  EXPECT_NE(error_of(self).find("nested more than four deep"), std::string::npos);
}

// An XDMF file with inline data: a quad and a triangle as a Mixed topology, a Tensor6 point
// attribute xx xy xz yy yz zz = (1, 0.5, 0, 2, 0, 9), in a Temporal collection whose second
// step takes its mesh by xi:include.
constexpr const char* kXdmf = R"X(<?xml version="1.0"?>
<!DOCTYPE Xdmf SYSTEM "Xdmf.dtd" [ <!ENTITY x "y"> ]>
<Xdmf Version="3.0" xmlns:xi="http://www.w3.org/2001/XInclude"><Domain>
 <Grid Name="series" GridType="Collection" CollectionType="Temporal">
  <Grid Name="step0">
   <Time Value="0"/>
   <Geometry GeometryType="XY"><DataItem Dimensions="5 2" Format="XML">
     0 0  1 0  1 1  0 1  2 0</DataItem></Geometry>
   <Topology TopologyType="Mixed" NumberOfElements="2"><DataItem Dimensions="9" Format="XML">
     5 0 1 2 3  4 1 4 2</DataItem></Topology>
   <Attribute Name="sigma" AttributeType="Tensor6" Center="Node"><DataItem Dimensions="5 6" Format="XML">
     1 0.5 0 2 0 9  1 0.5 0 2 0 9  1 0.5 0 2 0 9  1 0.5 0 2 0 9  1 0.5 0 2 0 9</DataItem></Attribute>
  </Grid>
  <Grid Name="step1">
   <xi:include xpointer="xpointer(/Xdmf/Domain/Grid/Grid[@Name='step0']/*[self::Topology or self::Geometry])"/>
   <Time Value="0.5"/>
   <Attribute Name="sigma" AttributeType="Scalar" Center="Cell"><DataItem Dimensions="2" Format="XML">
     7 8</DataItem></Attribute>
   <Attribute Name="sigma_xx" Center="Cell"><DataItem Dimensions="2" Format="XML">1 2</DataItem></Attribute>
   <Attribute Name="sigma_yy" Center="Cell"><DataItem Dimensions="2" Format="XML">3 4</DataItem></Attribute>
   <Attribute Name="sigma_xy" Center="Cell"><DataItem Dimensions="2" Format="XML">0 0</DataItem></Attribute>
  </Grid>
 </Grid>
</Domain></Xdmf>
)X";

TEST(Xdmf, InlineDataMixedCellsTensor6AndAnIncludedMesh) {
  TempDir d;
  const std::string path = d.write("inline.xdmf", kXdmf);
  ReadOptions first;
  first.time = "0";
  const TensorField2 f = read_tensor_field(path, first);
  EXPECT_EQ(f.mesh.points.size(), 5u);
  EXPECT_EQ(f.mesh.triangles.size(), 3u);  // the quad's two and the triangle
  for (const SymTensor2& t : f.tensors) {
    EXPECT_EQ(t.xx, 1);  // Tensor6 reordered to VTK's order, then projected: zz = 9 unused
    EXPECT_EQ(t.xy, 0.5);
    EXPECT_EQ(t.yy, 2);
  }
  // The last step: its mesh by xi:include, its stress as three cell arrays (one is not a
  // tensor, "sigma", a scalar: the components sigma_xx … are joined).
  const TensorField2 last = read_tensor_field(path);
  EXPECT_EQ(last.mesh.triangles.size(), 3u);
  bool joined = false;
  for (const std::string& n : last.notes)
    joined |= n.find("sigma_xx, sigma_yy, sigma_xy") != std::string::npos;
  EXPECT_TRUE(joined);
}

TEST(Xdmf, SolidsAndFilesWithoutAttributesSayWhatTheyHold) {
  TempDir d;
  const std::string solid = d.write("solid.xdmf", R"(<Xdmf><Domain><Grid Name="m">
<Geometry><DataItem Dimensions="4 3" Format="XML">0 0 0 1 0 0 0 1 0 0 0 1</DataItem></Geometry>
<Topology TopologyType="Tetrahedron"><DataItem Dimensions="1 4" Format="XML">0 1 2 3</DataItem></Topology>
<Attribute Name="s"><DataItem Dimensions="4" Format="XML">1 2 3 4</DataItem></Attribute>
</Grid></Domain></Xdmf>)");
  EXPECT_NE(error_of(solid).find("a 3-D solid"), std::string::npos) << error_of(solid);
  const std::string bare = d.write("bare.xdmf", R"(<Xdmf><Domain><Grid Name="mesh">
<Geometry GeometryType="XY"><DataItem Dimensions="3 2" Format="XML">0 0 1 0 0 1</DataItem></Geometry>
<Topology TopologyType="Triangle"><DataItem Dimensions="1 3" Format="XML">0 1 2</DataItem></Topology>
</Grid></Domain></Xdmf>)");
  EXPECT_NE(error_of(bare).find("grids 'mesh', none with an <Attribute>"), std::string::npos)
      << error_of(bare);
  const std::string missing_h5 = d.write("h5.xdmf", R"(<Xdmf><Domain><Grid Name="g">
<Geometry GeometryType="XY"><DataItem Dimensions="3 2" Format="HDF">gone.h5:/xy</DataItem></Geometry>
<Topology TopologyType="Triangle"><DataItem Dimensions="1 3" Format="XML">0 1 2</DataItem></Topology>
<Attribute Name="s"><DataItem Dimensions="3" Format="XML">1 2 3</DataItem></Attribute>
</Grid></Domain></Xdmf>)");
  EXPECT_NE(error_of(missing_h5).find("gone.h5"), std::string::npos) << error_of(missing_h5);
}

TEST(Vtp, PolygonsAndStripsWithCellDataInVtkOrder) {
  TempDir d;
  // A vertex (cell 0), a quad polygon [0,1]² (cell 1) and a strip of two triangles on [1,2]×[0,1]
  // (cell 2): cell data 5 (vertex), 1 (polygon), 2 (strip), as xx.
  const std::string path = d.write("p.vtp", R"(<VTKFile type="PolyData"><PolyData>
<Piece NumberOfPoints="6" NumberOfVerts="1" NumberOfPolys="1" NumberOfStrips="1">
<Points><DataArray type="Float32" NumberOfComponents="3" format="ascii">0 0 0 1 0 0 1 1 0 0 1 0 2 0 0 2 1 0</DataArray></Points>
<Verts><DataArray type="Int32" Name="connectivity" format="ascii">0</DataArray>
<DataArray type="Int32" Name="offsets" format="ascii">1</DataArray></Verts>
<Polys><DataArray type="Int32" Name="connectivity" format="ascii">0 1 2 3</DataArray>
<DataArray type="Int32" Name="offsets" format="ascii">4</DataArray></Polys>
<Strips><DataArray type="Int32" Name="connectivity" format="ascii">1 4 2 5</DataArray>
<DataArray type="Int32" Name="offsets" format="ascii">4</DataArray></Strips>
<CellData Tensors="stress"><DataArray type="Float64" Name="stress" NumberOfComponents="3" format="ascii">5 0 0 1 0 0 2 0 0</DataArray></CellData>
</Piece></PolyData></VTKFile>)");
  const TensorField2 f = read_tensor_field(path);
  EXPECT_EQ(f.mesh.triangles.size(), 4u);
  EXPECT_DOUBLE_EQ(f.tensors[0].xx, 1);  // point (0, 0): only the polygon's triangles
  EXPECT_DOUBLE_EQ(f.tensors[4].xx, 2);  // point (2, 0): only the strip's
}

TEST(NamedComponents, ToldOrRecognised) {
  VtkDataset ds;
  ds.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  ds.triangles = {{0, 1, 2}};
  for (const auto& [name, v] : {std::pair{"S11", 1.0}, {"S22", 2.0}, {"S12", 0.5}, {"S33", 9.0}})
    ds.point_arrays.push_back({name, 1, {v, v, v}});
  // Abaqus' names are recognised: xx, yy, xy (S33 alone makes no 3-D tensor: 4 of 6).
  const TensorField2 f = to_tensor_field(ds, "abaqus.vtu");
  EXPECT_EQ(f.tensors[0].xx, 1);
  EXPECT_EQ(f.tensors[0].xy, 0.5);
  EXPECT_EQ(f.tensors[0].yy, 2);
  // Told: any names, here swapped on purpose.
  const TensorField2 g = to_tensor_field(ds, "abaqus.vtu", "", "xx=S22, yy=S11, xy=S12");
  EXPECT_EQ(g.tensors[0].xx, 2);
  EXPECT_EQ(g.tensors[0].yy, 1);
  EXPECT_THROW(to_tensor_field(ds, "abaqus.vtu", "", "xx=S22,yy=NOPE,xy=S12"), InputError);
  EXPECT_THROW(to_tensor_field(ds, "abaqus.vtu", "", "xx=S22,qq=S11,xy=S12"), InputError);
  // Strain components are never joined as stress.
  VtkDataset strain = ds;
  for (VtkArray& a : strain.point_arrays)
    a.name = "strain_" + std::string(a.name == "S11"   ? "xx"
                                     : a.name == "S22" ? "yy"
                                     : a.name == "S12" ? "xy"
                                                       : "zz");
  EXPECT_THROW(to_tensor_field(strain, "strain.vtu"), InputError);
}

}  // namespace
}  // namespace tl

namespace tl {
namespace {

// Cell data fitted at the points (vtk_dataset.cpp): exact for a linear field, everywhere on a
// grid of right triangles, and no overshoot across a jump (two materials).
TEST(CellData, LinearFieldsExactJumpsWithoutOvershoot) {
  constexpr int n = 8;
  VtkDataset ds;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) ds.points.push_back({i / double(n), j / double(n), 0});
  const auto id = [](int i, int j) { return static_cast<uint32_t>(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      ds.triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      ds.triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
  const auto cell_array = [&](auto value) {
    VtkDataset d = ds;
    VtkArray a{"stress", 3, {}};
    for (const auto& t : ds.triangles) {
      const Vec3 c = (1.0 / 3.0) * (ds.points[t[0]] + ds.points[t[1]] + ds.points[t[2]]);
      const SymTensor2 s = value(c.x, c.y);
      a.values.insert(a.values.end(), {s.xx, s.yy, s.xy});
    }
    d.cell_arrays.push_back(a);
    return to_tensor_field(d, "cells.vtu");
  };
  const TensorField2 linear = cell_array([](double x, double y) {
    return SymTensor2{1 + 2 * x - y, 0.5 * y, 3 * x};
  });
  for (std::size_t v = 0; v < linear.mesh.points.size(); ++v) {
    const Vec2 p = linear.mesh.points[v];
    EXPECT_NEAR(linear.tensors[v].xx, 1 + 2 * p.x - p.y, 1e-12) << p.x << ", " << p.y;
    EXPECT_NEAR(linear.tensors[v].xy, 0.5 * p.y, 1e-12);
    EXPECT_NEAR(linear.tensors[v].yy, 3 * p.x, 1e-12);
  }
  // A jump along a diagonal line, 1 on one side and 3 on the other.
  const TensorField2 jump = cell_array([](double x, double y) {
    return SymTensor2{x + 0.7 * y < 0.8 ? 1.0 : 3.0, 0, 0};
  });
  for (const SymTensor2& t : jump.tensors) {
    EXPECT_GE(t.xx, 1.0 - 1e-12);
    EXPECT_LE(t.xx, 3.0 + 1e-12);
  }
}

}  // namespace
}  // namespace tl
