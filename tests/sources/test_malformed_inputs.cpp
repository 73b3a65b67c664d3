// Bad input → a clear error naming the file, the place and what was wrong; never a crash.
// Each case derives a broken file from a good fixture (or writes a tiny one) in a temp folder.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "sources/read_field.h"

namespace tl {
namespace {

namespace fs = std::filesystem;

std::string slurp(const std::string& name) {
  std::ifstream in(std::string(TL_TEST_DATA) + "/vtk/" + name, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string replace_once(std::string s, const std::string& from, const std::string& to) {
  const std::size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << "fixture lacks '" << from << "'";
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

// Replaces one character inside the text of the DataArray named `name` (after `skip` chars).
std::string corrupt_array_text(std::string s, const std::string& name, std::size_t skip, char c) {
  const std::size_t tag = s.find("Name=\"" + name + "\"");
  const std::size_t text = s.find('>', tag) + 1;
  std::size_t at = text;
  while (s[at] == ' ' || s[at] == '\n') ++at;
  s[at + skip] = c;
  return s;
}

const char* kTinyLegacyNoTensors =
    "# vtk DataFile Version 4.2\ntiny\nASCII\nDATASET POLYDATA\nPOINTS 4 float\n"
    "0 0 0 1 0 0 1 1 0 0 1 0\nPOLYGONS 2 8\n3 0 1 2\n3 0 2 3\n"
    "POINT_DATA 4\nSCALARS s float\nLOOKUP_TABLE default\n1 2 3 4\n";

struct BadInput {
  const char* name;
  const char* file_name;
  std::string content;
  const char* expected;  // a part of the message
};

std::vector<BadInput> cases() {
  const std::string ascii42 = slurp("poly_ascii_42.vtk");
  const std::string ugrid42 = slurp("ugrid_ascii_42.vtk");
  const std::string bin51 = slurp("poly_binary_51.vtk");
  const std::string vtu = slurp("binary.vtu");
  const std::string zlib = slurp("zlib_binary.vtu");
  const std::string appended = slurp("appended_raw.vtu");
  return {
      {"truncated ascii", "a.vtk", ascii42.substr(0, ascii42.size() / 2), "truncated file"},
      {"truncated binary", "b.vtk", bin51.substr(0, bin51.size() - 500), "truncated file"},
      {"point count too high", "c.vtk", replace_once(ascii42, "POINTS 81 float", "POINTS 82 float"),
       "expected a number in POINTS"},
      {"polygon size mismatch", "d.vtk",
       replace_once(ascii42, "POLYGONS 128 512", "POLYGONS 128 500"), "POLYGONS"},
      {"quad cell", "e.vtk", replace_once(ugrid42, "CELL_TYPES 128\n5\n", "CELL_TYPES 128\n9\n"),
       "VTK_QUAD (9) with 3 nodes (it has 4)"},
      {"wedge cell", "e2.vtk", replace_once(ugrid42, "CELL_TYPES 128\n5\n", "CELL_TYPES 128\n13\n"),
       "VTK_WEDGE (13) with 3 nodes (it has 6)"},
      {"non-convex polygon", "f.vtk",
       "# vtk DataFile Version 4.2\nq\nASCII\nDATASET POLYDATA\nPOINTS 4 float\n0 0 0 2 0 0 1 0.3 "
       "0 "
       "1 2 0\nPOLYGONS 1 5\n4 0 1 2 3\nPOINT_DATA 4\nTENSORS t float\n" +
           std::string(
               "1 0 0 0 1 0 0 0 1\n1 0 0 0 1 0 0 0 1\n1 0 0 0 1 0 0 0 1\n1 0 0 0 1 0 0 0 1\n"),
       "non-convex polygon (4 vertices)"},
      {"NaN tensor", "g.vtk",
       replace_once(ascii42, "TENSORS PointLoadTensors float\n-0.0267223",
                    "TENSORS PointLoadTensors float\nnan"),
       "point 0: non-finite tensor"},
      {"missing tensor array", "h.vtk", kTinyLegacyNoTensors, "no tensor array found"},
      {"huge point count", "i.vtk",
       replace_once(ascii42, "POINTS 81 float", "POINTS 1000000000000 float"),
       "more than the file's remaining"},
      {"unsupported dataset", "j.vtk",
       replace_once(ascii42, "DATASET POLYDATA", "DATASET STRUCTURED_POINTS"),
       "unsupported dataset type"},
      {"unknown keyword", "k.vtk", replace_once(ascii42, "POINT_DATA 81", "PIONT_DATA 81"),
       "unknown keyword 'PIONT_DATA'"},
      {"bad base64", "l.vtu", corrupt_array_text(vtu, "Points", 20, '*'), "bad base64 data"},
      {"bad zlib", "m.vtu", corrupt_array_text(zlib, "PointLoadTensors", 40, 'Q'),
       "does not decompress"},
      {"truncated xml", "n.vtu", vtu.substr(0, vtu.size() / 2), "malformed XML"},
      {"huge vtu point count", "o.vtu",
       replace_once(vtu, "NumberOfPoints=\"81\"", "NumberOfPoints=\"99999999999\""),
       "more than the file's"},
      {"wrong vtu type", "p.vtu",
       replace_once(vtu, "type=\"UnstructuredGrid\"", "type=\"ImageData\""),
       "expected type=\"UnstructuredGrid\" or \"PolyData\""},
      {"PolyData without its element", "pd.vtp",
       replace_once(vtu, "type=\"UnstructuredGrid\"", "type=\"PolyData\""), "missing <PolyData>"},
      {"appended offset past the end", "q.vtu",
       replace_once(appended, "offset=\"0\"", "offset=\"99999999\""), "beyond the end of the file"},
      {"vtu point count mismatch", "r.vtu",
       replace_once(vtu, "NumberOfPoints=\"81\"", "NumberOfPoints=\"80\""), "the data block holds"},
      {"empty file", "s.vtk", "", "the file is empty"},
      {"not vtk", "t.vtk", "hello world\n", "not a format tensorloom reads"},
      {"unknown compressor", "u.vtu",
       replace_once(zlib, "vtkZLibDataCompressor", "vtkLZ4DataCompressor"),
       "unsupported compressor"},
  };
}

TEST(MalformedInputs, EachGivesItsError) {
  const fs::path dir = fs::temp_directory_path() / ("tensorloom-bad-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  for (const BadInput& c : cases()) {
    const std::string path = (dir / c.file_name).string();
    {
      std::ofstream out(path, std::ios::binary);
      out << c.content;
    }
    try {
      read_tensor_field(path);
      ADD_FAILURE() << c.name << ": no error";
    } catch (const InputError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find(c.expected), std::string::npos) << c.name << " gave: " << msg;
      EXPECT_EQ(e.file(), path) << c.name;
      EXPECT_FALSE(e.fix().empty() && e.place().empty())
          << c.name << ": no place and no fix in: " << msg;
    }
  }
  fs::remove_all(dir);
}

TEST(MalformedInputs, MissingFileAndSizeLimit) {
  EXPECT_THROW(read_tensor_field("/nonexistent/field.vtu"), InputError);
  ReadOptions o;
  o.max_input_bytes = 100;
  try {
    read_tensor_field(std::string(TL_TEST_DATA) + "/vtk/binary.vtu", o);
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--max-input-bytes"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tl
