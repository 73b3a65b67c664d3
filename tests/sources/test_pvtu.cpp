// Parallel pieces (.pvtu): two .vtu pieces sharing an edge read as one field, shared points
// welded, point and cell data following; a missing piece is an error naming it.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/error.h"
#include "sources/read_field.h"

namespace tl {
namespace {

namespace fs = std::filesystem;

// A unit square [x0, x0+1] × [0, 1] as two triangles, point tensor (x, y, x + y) as
// (xx, yy, xy), cell tensor (c, 0, 0).
std::string piece(double x0, double c) {
  std::string pts, tens;
  for (const auto& [x, y] : {std::pair{x0, 0.0}, {x0 + 1, 0.0}, {x0 + 1, 1.0}, {x0, 1.0}}) {
    pts += std::to_string(x) + " " + std::to_string(y) + " 0  ";
    tens += std::to_string(x) + " " + std::to_string(y) + " " + std::to_string(x + y) + "  ";
  }
  return R"(<?xml version="1.0"?>
<VTKFile type="UnstructuredGrid" version="1.0" byte_order="LittleEndian">
  <UnstructuredGrid><Piece NumberOfPoints="4" NumberOfCells="2">
    <Points><DataArray type="Float64" NumberOfComponents="3" format="ascii">)" +
         pts + R"(</DataArray></Points>
    <Cells>
      <DataArray type="Int64" Name="connectivity" format="ascii">0 1 2 0 2 3</DataArray>
      <DataArray type="Int64" Name="offsets" format="ascii">3 6</DataArray>
      <DataArray type="UInt8" Name="types" format="ascii">5 5</DataArray>
    </Cells>
    <PointData><DataArray type="Float64" Name="stress" NumberOfComponents="3" format="ascii">)" +
         tens + R"(</DataArray></PointData>
    <CellData><DataArray type="Float64" Name="cell_stress" NumberOfComponents="3" format="ascii">)" +
         std::to_string(c) + " 0 0 " + std::to_string(c) + R"( 0 0</DataArray></CellData>
  </Piece></UnstructuredGrid>
</VTKFile>
)";
}

constexpr const char* kPvtu = R"(<?xml version="1.0"?>
<VTKFile type="PUnstructuredGrid" version="1.0" byte_order="LittleEndian">
  <PUnstructuredGrid GhostLevel="0">
    <PPointData><PDataArray type="Float64" Name="stress" NumberOfComponents="3"/></PPointData>
    <PPoints><PDataArray type="Float64" NumberOfComponents="3"/></PPoints>
    <Piece Source="out/p0.vtu"/>
    <Piece Source="out/p1.vtu"/>
  </PUnstructuredGrid>
</VTKFile>
)";

struct TempDir {
  fs::path dir = fs::temp_directory_path() / ("tensorloom-pvtu-" + std::to_string(::getpid()));
  TempDir() { fs::create_directories(dir / "out"); }
  ~TempDir() { fs::remove_all(dir); }
  void write(const std::string& name, const std::string& text) const {
    std::ofstream(dir / name) << text;
  }
};

TEST(Pvtu, PiecesMergeAndSharedPointsWeld) {
  const TempDir t;
  t.write("out/p0.vtu", piece(0, 1));
  t.write("out/p1.vtu", piece(1, 3));
  t.write("run.pvtu", kPvtu);
  ReadOptions o;
  o.tensor_array = "stress";
  const TensorField2 f = read_tensor_field((t.dir / "run.pvtu").string(), o);
  EXPECT_EQ(f.mesh.points.size(), 6u);  // 8 written, the 2 on x = 1 welded
  EXPECT_EQ(f.mesh.triangles.size(), 4u);
  for (std::size_t i = 0; i < f.mesh.points.size(); ++i) {
    const Vec2 p = f.mesh.points[i];
    EXPECT_DOUBLE_EQ(f.tensors[i].xx, p.x);
    EXPECT_DOUBLE_EQ(f.tensors[i].yy, p.y);
    EXPECT_DOUBLE_EQ(f.tensors[i].xy, p.x + p.y);
  }
  ASSERT_GE(f.notes.size(), 2u);
  EXPECT_NE(f.notes[0].find("2 pieces"), std::string::npos) << f.notes[0];
  bool welded = false;
  for (const std::string& n : f.notes) welded |= n.find("2 coincident points welded") == 0;
  EXPECT_TRUE(welded) << f.notes[1];
  // Cell data follows the cells of each piece: a point of piece 1 only has 3, the shared edge
  // the area-weighted mean of both pieces' triangles around it.
  o.tensor_array = "cell_stress";
  const TensorField2 c = read_tensor_field((t.dir / "run.pvtu").string(), o);
  for (std::size_t i = 0; i < c.mesh.points.size(); ++i) {
    const Vec2 p = c.mesh.points[i];
    if (p.x == 2) {
      EXPECT_DOUBLE_EQ(c.tensors[i].xx, 3);
    } else if (p.x == 0) {
      EXPECT_DOUBLE_EQ(c.tensors[i].xx, 1);
    } else {
      EXPECT_GT(c.tensors[i].xx, 1);
      EXPECT_LT(c.tensors[i].xx, 3);
    }
  }
}

TEST(Pvtu, AMissingPieceIsNamed) {
  const TempDir t;
  t.write("out/p0.vtu", piece(0, 1));
  t.write("run.pvtu", kPvtu);
  try {
    read_tensor_field((t.dir / "run.pvtu").string());
    ADD_FAILURE() << "read without its second piece";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("p1.vtu"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tl
