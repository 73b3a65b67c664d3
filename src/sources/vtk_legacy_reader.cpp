#include "sources/vtk_legacy_reader.h"

#include "sources/vtk_cells.h"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>

#include "core/error.h"
#include "sources/byte_reader.h"

namespace tl {
namespace {

// Byte size of a legacy VTK data type name; 0 when unknown.
std::size_t type_size(std::string_view type) {
  if (type == "unsigned_char" || type == "char" || type == "bit") return 1;
  if (type == "unsigned_short" || type == "short") return 2;
  if (type == "unsigned_int" || type == "int" || type == "float") return 4;
  if (type == "unsigned_long" || type == "long" || type == "double" || type == "vtktypeint64" ||
      type == "vtktypeuint64" || type == "vtkIdType")
    return 8;
  return 0;
}

template <typename T>
T load_big_endian(const char* p) {
  T v;
  char b[sizeof(T)];
  std::memcpy(b, p, sizeof(T));
  if constexpr (std::endian::native == std::endian::little) std::reverse(b, b + sizeof(T));
  std::memcpy(&v, b, sizeof(T));
  return v;
}

double decode_binary(std::string_view type, const char* p) {
  if (type == "float") return load_big_endian<float>(p);
  if (type == "double") return load_big_endian<double>(p);
  if (type == "int") return load_big_endian<int32_t>(p);
  if (type == "unsigned_int") return load_big_endian<uint32_t>(p);
  if (type == "short") return load_big_endian<int16_t>(p);
  if (type == "unsigned_short") return load_big_endian<uint16_t>(p);
  if (type == "char") return static_cast<double>(static_cast<signed char>(*p));
  if (type == "unsigned_char" || type == "bit") return static_cast<unsigned char>(*p);
  if (type == "vtktypeuint64" || type == "unsigned_long")
    return static_cast<double>(load_big_endian<uint64_t>(p));
  return static_cast<double>(load_big_endian<int64_t>(p));
}

class LegacyParser {
 public:
  LegacyParser(const std::vector<char>& bytes, const std::string& file) : in_(bytes, file) {}

  VtkDataset parse();

 private:
  ByteReader in_;
  bool binary_ = false;
  VtkDataset ds_;
  bool have_cells_ = false;
  std::size_t polydata_skipped_ = 0;              // VERTICES and LINES cells
  std::vector<uint32_t> polygon_of_triangle_;     // POLYDATA: the polygon each triangle came from
  std::vector<int64_t> cell_offsets_, cell_ids_;  // cells of an UNSTRUCTURED_GRID
  std::vector<int64_t> cell_types_;

  void parse_header();
  std::size_t read_count(const char* what);
  std::vector<double> read_values(std::size_t n, std::string_view type, const std::string& what);
  // Values that must be whole numbers (offsets, point ids, cell types), checked before any
  // conversion: a float such as 7e22 or NaN does not fit an integer.
  std::vector<int64_t> read_whole_numbers(std::size_t n, std::string_view type,
                                          const std::string& what);
  void read_cell_block(const std::string& section, std::vector<int64_t>& offsets,
                       std::vector<int64_t>& ids);
  void read_polygons(const std::string& section);
  void read_attributes(std::size_t tuples, std::vector<VtkArray>& out, std::string& active);
  void read_field(std::size_t tuples, bool keep, std::vector<VtkArray>& out);
  void skip_metadata();
  void build_triangles();
};

void LegacyParser::parse_header() {
  const std::string_view magic = in_.rest_of_line();
  if (magic.substr(0, 5) != "# vtk") {
    in_.fail("not a legacy VTK file: the first line must start with '# vtk DataFile Version'",
             "give a .vtk file written by VTK, or a .vtu file");
  }
  in_.rest_of_line();  // title
  const std::string_view format = in_.expect_token("ASCII or BINARY");
  if (format == "BINARY")
    binary_ = true;
  else if (format != "ASCII")
    in_.fail("expected ASCII or BINARY, found '" + std::string(format) + "'");
  const std::string_view dataset = in_.expect_token("DATASET");
  if (dataset != "DATASET") in_.fail("expected DATASET, found '" + std::string(dataset) + "'");
  const std::string_view kind = in_.expect_token("dataset type");
  if (kind != "POLYDATA" && kind != "UNSTRUCTURED_GRID") {
    in_.fail("unsupported dataset type " + std::string(kind),
             "tensorloom reads triangulated POLYDATA or UNSTRUCTURED_GRID; convert the data "
             "(e.g. vtkDataSetTriangleFilter)");
  }
}

std::size_t LegacyParser::read_count(const char* what) {
  const std::string_view t = in_.expect_token(what);
  uint64_t value = 0;
  const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), value);
  if (ec != std::errc() || ptr != t.data() + t.size())
    in_.fail(std::string("expected a count (") + what + "), found '" + std::string(t) + "'");
  // Every value takes at least one byte of the file (ASCII: a digit; binary: the value), so a
  // count above the bytes left is impossible: refuse it before allocating anything.
  if (value > in_.remaining())
    in_.fail(std::string(what) + " claims " + std::to_string(value) +
                 " entries, more than the file's remaining " + std::to_string(in_.remaining()) +
                 " bytes can hold",
             "the file is truncated or its header is corrupt");
  return static_cast<std::size_t>(value);
}

std::vector<double> LegacyParser::read_values(std::size_t n, std::string_view type,
                                              const std::string& what) {
  const std::size_t size = type_size(type);
  if (size == 0) in_.fail("unknown data type '" + std::string(type) + "' for " + what);
  std::vector<double> out;
  if (binary_) {
    in_.rest_of_line();  // binary data starts after the line that announces it
    if (n > in_.remaining() / size)
      in_.fail("truncated file: " + what + " needs " + std::to_string(n) + " values of " +
                   std::to_string(size) + " bytes, only " + std::to_string(in_.remaining()) +
                   " bytes are left",
               "the file is incomplete; write it again");
    const char* p = in_.take(n * size, what);
    out.resize(n);
    for (std::size_t i = 0; i < n; ++i) out[i] = decode_binary(type, p + i * size);
    return out;
  }
  out.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::string_view t = in_.token();
    if (t.empty())
      in_.fail("truncated file: " + what + " has " + std::to_string(i) + " of " +
                   std::to_string(n) + " values",
               "the file is incomplete; write it again");
    double v = 0;
    const auto [ptr, ec] = std::from_chars(t.data(), t.data() + t.size(), v);
    if (ec == std::errc::result_out_of_range) {
      v = t[0] == '-' ? -std::numeric_limits<double>::infinity()
                      : std::numeric_limits<double>::infinity();
    } else if (ec != std::errc() || ptr != t.data() + t.size()) {
      // VTK writes non-finite values as "nan", "inf", "-inf" (from_chars takes them).
      in_.fail("expected a number in " + what + ", found '" + std::string(t) + "'");
    }
    out[i] = v;
  }
  return out;
}

std::vector<int64_t> LegacyParser::read_whole_numbers(std::size_t n, std::string_view type,
                                                      const std::string& what) {
  const std::vector<double> values = read_values(n, type, what);
  std::vector<int64_t> out(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double v = values[i];
    if (!(std::abs(v) <= 9.0e15) || v != std::floor(v))
      in_.fail(what + " entry " + std::to_string(i) + " is " + std::to_string(v) +
                   ", not a whole number of reasonable size",
               "the file is corrupt");
    out[i] = static_cast<int64_t>(v);
  }
  return out;
}

// Reads a cell section in either layout into CSR form (offsets has cells + 1 entries).
void LegacyParser::read_cell_block(const std::string& section, std::vector<int64_t>& offsets,
                                   std::vector<int64_t>& ids) {
  const std::size_t a = read_count((section + " count").c_str());
  const std::size_t b = read_count((section + " size").c_str());
  // Peek: the 5.1 layout continues with an OFFSETS array.
  ByteReader peek = in_;
  const std::string_view next = peek.token();
  offsets.clear(), ids.clear();
  if (next == "OFFSETS") {
    in_.token();
    const std::string type(in_.expect_token("OFFSETS type"));
    const auto off = read_whole_numbers(a, type, section + " OFFSETS");
    const std::string_view conn = in_.expect_token("CONNECTIVITY");
    if (conn != "CONNECTIVITY")
      in_.fail("expected CONNECTIVITY, found '" + std::string(conn) + "'");
    const std::string ctype(in_.expect_token("CONNECTIVITY type"));
    const auto con = read_whole_numbers(b, ctype, section + " CONNECTIVITY");
    offsets.assign(off.begin(), off.end());
    ids.assign(con.begin(), con.end());
    if (offsets.empty()) offsets.push_back(0);
    if (offsets.front() != 0 || offsets.back() != static_cast<int64_t>(ids.size()))
      in_.fail(section + " OFFSETS must start at 0 and end at the connectivity size " +
               std::to_string(ids.size()));
    for (std::size_t i = 1; i < offsets.size(); ++i)
      if (offsets[i] < offsets[i - 1])
        in_.fail(section + " OFFSETS decrease at entry " + std::to_string(i));
    return;
  }
  const auto raw = read_whole_numbers(b, "int", section);
  offsets.reserve(a + 1);
  offsets.push_back(0);
  std::size_t k = 0;
  for (std::size_t c = 0; c < a; ++c) {
    if (k >= raw.size())
      in_.fail(section + ": cell " + std::to_string(c) + " lies beyond the declared size " +
               std::to_string(b));
    const int64_t count = raw[k++];
    if (count < 0 || static_cast<std::size_t>(count) > raw.size() - k)
      in_.fail(section + ": cell " + std::to_string(c) + " claims " + std::to_string(count) +
               " vertices, more than the declared size " + std::to_string(b) + " holds");
    for (int64_t j = 0; j < count; ++j) ids.push_back(raw[k++]);
    offsets.push_back(static_cast<int64_t>(ids.size()));
  }
  if (k != raw.size())
    in_.fail(section + ": the declared size " + std::to_string(b) + " does not match the " +
             std::to_string(a) + " cells (" + std::to_string(k) + " entries used)");
}

void LegacyParser::read_polygons(const std::string& section) {
  std::vector<int64_t> offsets, ids;
  read_cell_block(section, offsets, ids);
  const std::size_t cells = offsets.size() - 1;
  if (section == "TRIANGLE_STRIPS") {
    if (cells > 0)
      in_.fail("the file has " + std::to_string(cells) +
                   " TRIANGLE_STRIPS cells; tensorloom does not read strips",
               "convert them to triangles (e.g. vtkTriangleFilter)");
    return;
  }
  if (section != "POLYGONS") {
    // Vertex and line cells: boundary elements beside the faces; skipped, counted. In cell
    // data they come before the polygons (VTK's order: verts, lines, polys).
    polydata_skipped_ += cells;
    ds_.skipped_cells += cells;
    ds_.cells += cells;
    return;
  }
  for (std::size_t c = 0; c < cells; ++c) {
    std::vector<uint32_t> cell;
    for (int64_t j = offsets[c]; j < offsets[c + 1]; ++j) {
      const int64_t id = ids[static_cast<std::size_t>(j)];
      if (id < 0 || id > UINT32_MAX)
        in_.fail("POLYGONS cell " + std::to_string(c) + ": bad point id " + std::to_string(id));
      cell.push_back(static_cast<uint32_t>(id));
    }
    const std::size_t before = ds_.triangles.size();
    split_vtk_cell(7, cell, ds_.points, in_.file(), "POLYGONS cell " + std::to_string(c),
                   ds_.triangles);
    for (std::size_t t = before; t < ds_.triangles.size(); ++t)
      polygon_of_triangle_.push_back(static_cast<uint32_t>(c));
  }
  ds_.cells += cells;
  have_cells_ = true;
}

void LegacyParser::skip_metadata() {
  // A METADATA block ends at the first empty line.
  in_.rest_of_line();
  while (!in_.at_end()) {
    const std::string_view line = in_.rest_of_line();
    if (line.find_first_not_of(" \t\r") == std::string_view::npos) break;
  }
}

void LegacyParser::read_field(std::size_t tuples, bool keep, std::vector<VtkArray>& out) {
  in_.expect_token("FIELD name");
  const std::size_t arrays = read_count("FIELD array count");
  for (std::size_t k = 0; k < arrays; ++k) {
    ByteReader peek = in_;
    if (peek.token() == "METADATA") {
      in_.token();
      skip_metadata();
    }
    VtkArray a;
    a.name = std::string(in_.expect_token("field array name"));
    a.components = static_cast<int>(read_count("field array components"));
    const std::size_t n = read_count("field array tuples");
    const std::string type(in_.expect_token("field array type"));
    if (tuples != 0 && n != tuples)
      in_.fail("field array '" + a.name + "' has " + std::to_string(n) + " tuples, expected " +
               std::to_string(tuples));
    if (a.components < 1 ||
        (a.components > 0 && n > in_.remaining() / static_cast<std::size_t>(a.components)))
      in_.fail("field array '" + a.name + "' claims more values than the file holds",
               "the file is truncated or corrupt");
    a.values =
        read_values(n * static_cast<std::size_t>(a.components), type, "array '" + a.name + "'");
    if (keep) out.push_back(std::move(a));
  }
}

// Reads POINT_DATA or CELL_DATA attributes until the next section keyword.
void LegacyParser::read_attributes(std::size_t tuples, std::vector<VtkArray>& out,
                                   std::string& active) {
  while (!in_.at_end()) {
    ByteReader peek = in_;
    const std::string_view key = peek.token();
    if (key.empty()) {
      in_ = peek;
      return;
    }
    if (key == "POINT_DATA" || key == "CELL_DATA") return;
    in_.token();
    const std::string k(key);
    if (k == "METADATA") {
      skip_metadata();
      continue;
    }
    if (k == "FIELD") {
      read_field(tuples, true, out);
      continue;
    }
    VtkArray a;
    a.name = std::string(in_.expect_token("attribute name"));
    std::string type;
    if (k == "SCALARS") {
      type = in_.expect_token("SCALARS type");
      // Optional component count, then LOOKUP_TABLE.
      ByteReader p2 = in_;
      std::string_view maybe = p2.token();
      if (maybe != "LOOKUP_TABLE")
        a.components = static_cast<int>(read_count("SCALARS components"));
      if (a.components < 1 || a.components > 4) in_.fail("SCALARS needs 1 to 4 components");
      const std::string_view lut = in_.expect_token("LOOKUP_TABLE");
      if (lut != "LOOKUP_TABLE")
        in_.fail("expected LOOKUP_TABLE, found '" + std::string(lut) + "'");
      in_.expect_token("lookup table name");
    } else if (k == "VECTORS" || k == "NORMALS") {
      type = in_.expect_token("type");
      a.components = 3;
    } else if (k == "TENSORS") {
      type = in_.expect_token("TENSORS type");
      a.components = 9;
      if (active.empty()) active = a.name;
    } else if (k == "TENSORS6") {
      type = in_.expect_token("TENSORS6 type");
      a.components = 6;
      if (active.empty()) active = a.name;
    } else if (k == "TEXTURE_COORDINATES") {
      a.components = static_cast<int>(read_count("texture dimension"));
      type = in_.expect_token("type");
    } else if (k == "COLOR_SCALARS") {
      a.components = static_cast<int>(read_count("colour components"));
      type = binary_ ? "unsigned_char" : "float";
    } else if (k == "LOOKUP_TABLE") {
      const std::size_t n = read_count("lookup table size");
      read_values(4 * n, binary_ ? "unsigned_char" : "float", "LOOKUP_TABLE");
      continue;
    } else {
      in_.fail("unknown attribute keyword '" + k + "'",
               "expected SCALARS, VECTORS, NORMALS, TENSORS, FIELD, POINT_DATA or CELL_DATA");
    }
    if (a.components < 1 || tuples > in_.remaining() / static_cast<std::size_t>(a.components))
      in_.fail("attribute '" + a.name + "' claims more values than the file holds",
               "the file is truncated or corrupt");
    a.values =
        read_values(tuples * static_cast<std::size_t>(a.components), type, k + " '" + a.name + "'");
    out.push_back(std::move(a));
  }
}

void LegacyParser::build_triangles() {
  if (cell_types_.size() + 1 != cell_offsets_.size())
    in_.fail("CELL_TYPES has " + std::to_string(cell_types_.size()) + " entries for " +
             std::to_string(cell_offsets_.size() - 1) + " cells");
  for (std::size_t c = 0; c < cell_types_.size(); ++c) {
    std::vector<uint32_t> cell;
    const std::string where = "cell " + std::to_string(c);
    for (int64_t j = cell_offsets_[c]; j < cell_offsets_[c + 1]; ++j) {
      const int64_t id = cell_ids_[static_cast<std::size_t>(j)];
      if (id < 0 || id > UINT32_MAX)
        throw InputError(in_.file(), where, "bad point id " + std::to_string(id), "");
      cell.push_back(static_cast<uint32_t>(id));
    }
    const int type = static_cast<int>(std::clamp<int64_t>(cell_types_[c], -1, 1000));
    add_vtk_cell(type, cell, c, in_.file(), where, ds_);
  }
  ds_.cells = cell_types_.size();
}

VtkDataset LegacyParser::parse() {
  parse_header();
  in_.set_binary(binary_);
  bool have_points = false;
  while (true) {
    const std::string_view key = in_.token();
    if (key.empty()) break;
    const std::string k(key);
    if (k == "POINTS") {
      const std::size_t n = read_count("POINTS count");
      const std::string type(in_.expect_token("POINTS type"));
      if (n > in_.remaining() / 3)
        in_.fail("POINTS claims more values than the file holds",
                 "the file is truncated or corrupt");
      const auto xyz = read_values(3 * n, type, "POINTS");
      ds_.points.resize(n);
      for (std::size_t i = 0; i < n; ++i)
        ds_.points[i] = {xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]};
      have_points = true;
    } else if (k == "POLYGONS" || k == "VERTICES" || k == "LINES" || k == "TRIANGLE_STRIPS") {
      read_polygons(k);
    } else if (k == "CELLS") {
      read_cell_block("CELLS", cell_offsets_, cell_ids_);
      have_cells_ = true;
    } else if (k == "CELL_TYPES") {
      const std::size_t n = read_count("CELL_TYPES count");
      const auto types = read_whole_numbers(n, "int", "CELL_TYPES");
      cell_types_.assign(types.begin(), types.end());
    } else if (k == "POINT_DATA") {
      const std::size_t n = read_count("POINT_DATA count");
      if (n != ds_.points.size())
        in_.fail("POINT_DATA has " + std::to_string(n) + " tuples, but the file has " +
                 std::to_string(ds_.points.size()) + " points");
      read_attributes(n, ds_.point_arrays, ds_.active_tensors);
    } else if (k == "CELL_DATA") {
      // One tuple per cell (VTK's order); triangle_cell maps the triangles back to them
      // (checked where a cell array is used: vtk_dataset.cpp).
      const std::size_t n = read_count("CELL_DATA count");
      read_attributes(n, ds_.cell_arrays, ds_.active_cell_tensors);
    } else if (k == "FIELD") {
      read_field(0, true, ds_.field_arrays);
    } else if (k == "METADATA") {
      skip_metadata();
    } else {
      in_.fail("unknown keyword '" + k + "'",
               "expected POINTS, POLYGONS, CELLS, CELL_TYPES, POINT_DATA, CELL_DATA or FIELD");
    }
  }
  if (!have_points) in_.fail("the file has no POINTS section");
  if (!cell_offsets_.empty() || !cell_types_.empty()) {
    build_triangles();
  } else {
    for (uint32_t polygon : polygon_of_triangle_)
      ds_.triangle_cell.push_back(static_cast<uint32_t>(polydata_skipped_) + polygon);
  }
  if (!have_cells_) in_.fail("the file has no cells (POLYGONS or CELLS)");
  return std::move(ds_);
}

}  // namespace

VtkDataset read_vtk_legacy(const std::vector<char>& bytes, const std::string& file) {
  return LegacyParser(bytes, file).parse();
}

}  // namespace tl
