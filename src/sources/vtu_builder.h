// vtu_builder.h — writes any unstructured grid as a VTK XML .vtu (appended raw binary,
// little endian, UInt64 headers), for the field writer and the segmentation export; poly-lines
// alone also as a .vtp (PolyData), for the trajectories.
//
//   VtuBuilder b;
//   b.points = {...};                                 // x, y, z triples
//   b.add_cell(VtuBuilder::kPolygon, {0, 1, 2, 3});
//   b.point_array("tauR", 1, values);  b.cell_array("class", 1, classes);
//   b.write("out.vtu", "a comment");                  // atomically (temporary name + rename)
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace tl {

class VtuBuilder {
 public:
  static constexpr uint8_t kVertex = 1, kPolyLine = 4, kTriangle = 5, kPolygon = 7;

  std::vector<double> points;  // 3 per point

  void add_cell(uint8_t type, const std::vector<int64_t>& vertices);
  void point_array(const std::string& name, int components, std::vector<double> values);
  void cell_array(const std::string& name, int components, std::vector<double> values);
  void field_array(const std::string& name, int components, std::vector<double> values);
  // Marks the active attribute arrays ParaView picks by default.
  std::string active_tensors, active_scalars;

  void write(const std::string& path, const std::string& comment) const;
  // The same as a VTK XML PolyData (.vtp) file: every cell must be a poly-line.
  void write_poly_lines(const std::string& path, const std::string& comment) const;

 private:
  void write_as(const std::string& path, const std::string& comment, bool poly) const;
  struct Array {
    std::string name;
    int components;
    std::vector<double> values;
  };
  std::vector<int64_t> connectivity_, offsets_;
  std::vector<uint8_t> types_;
  std::vector<Array> point_arrays_, cell_arrays_, field_arrays_;
};

}  // namespace tl
