#include "sources/vtu_builder.h"

#include <bit>
#include <cstring>
#include <sstream>
#include <stdexcept>

#include "core/atomic_file.h"
#include "core/xml_escape.h"

namespace tl {
namespace {

// An appended block: UInt64 byte count, then the raw little-endian values.
template <typename T>
std::vector<char> block(const std::vector<T>& values) {
  const uint64_t n = values.size() * sizeof(T);
  std::vector<char> b(8 + n);
  std::memcpy(b.data(), &n, 8);
  if (n) std::memcpy(b.data() + 8, values.data(), n);
  return b;
}

}  // namespace

void VtuBuilder::add_cell(uint8_t type, const std::vector<int64_t>& vertices) {
  connectivity_.insert(connectivity_.end(), vertices.begin(), vertices.end());
  offsets_.push_back(static_cast<int64_t>(connectivity_.size()));
  types_.push_back(type);
}

void VtuBuilder::point_array(const std::string& name, int components, std::vector<double> values) {
  point_arrays_.push_back({name, components, std::move(values)});
}
void VtuBuilder::cell_array(const std::string& name, int components, std::vector<double> values) {
  cell_arrays_.push_back({name, components, std::move(values)});
}
void VtuBuilder::field_array(const std::string& name, int components, std::vector<double> values) {
  field_arrays_.push_back({name, components, std::move(values)});
}

void VtuBuilder::write(const std::string& path, const std::string& comment) const {
  write_as(path, comment, false);
}

void VtuBuilder::write_poly_lines(const std::string& path, const std::string& comment) const {
  for (uint8_t t : types_)
    if (t != kPolyLine) throw std::logic_error("VtuBuilder::write_poly_lines: a cell not a line");
  write_as(path, comment, true);
}

void VtuBuilder::write_as(const std::string& path, const std::string& comment, bool poly) const {
  static_assert(std::endian::native == std::endian::little,
                "the writer assumes a little-endian host");
  std::vector<std::vector<char>> blocks;
  uint64_t offset = 0;
  std::ostringstream xml;
  const auto place = [&](const std::string& attrs, std::vector<char> bytes) {
    xml << "        <DataArray " << attrs << " format=\"appended\" offset=\"" << offset << "\"/>\n";
    offset += bytes.size();
    blocks.push_back(std::move(bytes));
  };
  const auto arrays = [&](const std::vector<Array>& list, bool field) {
    for (const Array& a : list) {
      std::string attrs = "type=\"Float64\" Name=\"" + xml_escaped(a.name) +
                          "\" NumberOfComponents=\"" + std::to_string(a.components) + "\"";
      if (field)
        attrs +=
            " NumberOfTuples=\"" +
            std::to_string(a.values.size() / static_cast<std::size_t>(std::max(1, a.components))) +
            "\"";
      place(attrs, block(a.values));
    }
  };
  const std::size_t n_points = points.size() / 3;
  const char* kind = poly ? "PolyData" : "UnstructuredGrid";
  xml << "<?xml version=\"1.0\"?>\n<!-- " << xml_escaped(comment) << " -->\n"
      << "<VTKFile type=\"" << kind << "\" version=\"1.0\" byte_order=\"LittleEndian\" "
      << "header_type=\"UInt64\">\n"
      << "  <" << kind << ">\n";
  if (!field_arrays_.empty()) {
    xml << "    <FieldData>\n";
    arrays(field_arrays_, true);
    xml << "    </FieldData>\n";
  }
  xml << "    <Piece NumberOfPoints=\"" << n_points << "\" "
      << (poly ? "NumberOfLines" : "NumberOfCells") << "=\"" << types_.size() << "\">\n";
  xml << "      <PointData";
  if (!active_tensors.empty()) xml << " Tensors=\"" << xml_escaped(active_tensors) << "\"";
  if (!active_scalars.empty()) xml << " Scalars=\"" << xml_escaped(active_scalars) << "\"";
  xml << ">\n";
  arrays(point_arrays_, false);
  xml << "      </PointData>\n      <CellData>\n";
  arrays(cell_arrays_, false);
  xml << "      </CellData>\n      <Points>\n";
  place("type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\"", block(points));
  // PolyData keeps its lines in <Lines> (no cell types); an unstructured grid in <Cells>.
  xml << "      </Points>\n      <" << (poly ? "Lines" : "Cells") << ">\n";
  place("type=\"Int64\" Name=\"connectivity\"", block(connectivity_));
  place("type=\"Int64\" Name=\"offsets\"", block(offsets_));
  if (!poly) place("type=\"UInt8\" Name=\"types\"", block(types_));
  xml << "      </" << (poly ? "Lines" : "Cells") << ">\n    </Piece>\n  </" << kind
      << ">\n  <AppendedData encoding=\"raw\">\n   _";

  write_file_atomically(path, [&](std::ostream& out) {
    const std::string head = xml.str();
    out.write(head.data(), static_cast<std::streamsize>(head.size()));
    for (const auto& b : blocks) out.write(b.data(), static_cast<std::streamsize>(b.size()));
    out << "\n  </AppendedData>\n</VTKFile>\n";
  });
}

}  // namespace tl
