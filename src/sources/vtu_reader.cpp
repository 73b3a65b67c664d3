#include "sources/vtu_reader.h"

#include "sources/vtk_cells.h"

#include <zlib.h>

#include <algorithm>
#include <bit>
#include <cctype>
#include <charconv>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "core/error.h"
#include "sources/base64.h"
#include "sources/xml_lite.h"

namespace tl {
namespace {

// Reverses the first n (1, 2, 4 or 8) bytes of b. By constant lengths: with a variable one GCC 12
// at -march=x86-64-v3 warns that its vectorized swap may write past an 8-byte b.
void reverse_bytes(unsigned char (&b)[8], std::size_t n) {
  switch (n) {
    case 2:
      std::reverse(b, b + 2);
      break;
    case 4:
      std::reverse(b, b + 4);
      break;
    case 8:
      std::reverse(b, b + 8);
      break;
    default:
      break;  // one byte: nothing to swap
  }
}

enum class Kind { kInt, kUInt, kFloat };
struct DataType {
  Kind kind = Kind::kFloat;
  std::size_t size = 0;
};

std::optional<DataType> parse_type(const std::string& t) {
  static const std::pair<const char*, DataType> table[] = {
      {"Int8", {Kind::kInt, 1}},     {"UInt8", {Kind::kUInt, 1}},  {"Int16", {Kind::kInt, 2}},
      {"UInt16", {Kind::kUInt, 2}},  {"Int32", {Kind::kInt, 4}},   {"UInt32", {Kind::kUInt, 4}},
      {"Int64", {Kind::kInt, 8}},    {"UInt64", {Kind::kUInt, 8}}, {"Float32", {Kind::kFloat, 4}},
      {"Float64", {Kind::kFloat, 8}}};
  for (const auto& [name, type] : table)
    if (t == name) return type;
  return std::nullopt;
}

// Where a DataArray's bytes come from: a window of the file (appended raw) or base64 text.
class ByteSource {
 public:
  ByteSource(const char* data, std::size_t size) : raw_(data), raw_size_(size) {}
  explicit ByteSource(std::string_view base64) : b64_(Base64Stream(base64)) {}

  // Appends n bytes to out; false when the data ends early.
  bool read(std::size_t n, std::vector<unsigned char>& out) {
    if (b64_) return b64_->read(n, out);
    if (n > raw_size_ - raw_pos_) return false;
    out.insert(out.end(), raw_ + raw_pos_, raw_ + raw_pos_ + n);
    raw_pos_ += n;
    return true;
  }

 private:
  const char* raw_ = nullptr;
  std::size_t raw_size_ = 0, raw_pos_ = 0;
  std::optional<Base64Stream> b64_;
};

struct FileContext {
  const std::vector<char>& bytes;
  const std::string& file;
  const XmlDocument& doc;
  bool little_endian = true;
  std::size_t header_size = 4;
  bool compressed = false;
  bool poly_data = false;  // a .vtp: PolyData's cell blocks instead of <Cells>
};

class ArrayDecoder {
 public:
  ArrayDecoder(const FileContext& ctx, const XmlElement& e, std::string label)
      : ctx_(ctx), e_(e), label_(std::move(label)) {}

  [[noreturn]] void fail(const std::string& what, const std::string& fix = "") const {
    throw InputError(ctx_.file, label_ + " (line " + std::to_string(e_.line) + ")", what,
                     fix.empty() ? "the file is corrupt or truncated; write it again" : fix);
  }

  int components() const {
    const auto c = e_.number_attribute("NumberOfComponents");
    if (!c) return 1;
    int v = 0;
    const auto [p, ec] = std::from_chars(c->data(), c->data() + c->size(), v);
    if (ec != std::errc() || p != c->data() + c->size() || v < 1 || v > 64)
      fail("NumberOfComponents must be 1 to 64, found '" + std::string(*c) + "'");
    return v;
  }

  // Decodes exactly `count` values (throws when the data holds another number).
  std::vector<double> decode(std::size_t count) const {
    const std::string* type_name = e_.attribute("type");
    if (!type_name) fail("DataArray has no type attribute");
    const auto type = parse_type(*type_name);
    if (!type)
      fail("unsupported DataArray type '" + *type_name + "'", "use a numeric type (Int8…Float64)");
    const std::string* format = e_.attribute("format");
    const std::string fmt = format ? *format : "ascii";
    if (fmt == "ascii") return decode_ascii(count);
    if (count > std::numeric_limits<std::size_t>::max() / type->size) fail("array size overflows");
    std::vector<unsigned char> raw;
    try {
      if (fmt == "binary") {
        ByteSource src{e_.text};
        raw = read_block(src, count * type->size);
      } else if (fmt == "appended") {
        raw = read_appended(count * type->size);
      } else {
        fail("unknown DataArray format '" + fmt + "'", "use ascii, binary or appended");
      }
    } catch (const std::invalid_argument& bad_base64) {
      fail(std::string("bad base64 data: ") + bad_base64.what());
    }
    return convert(raw, *type, count);
  }

 private:
  const FileContext& ctx_;
  const XmlElement& e_;
  std::string label_;

  std::vector<double> decode_ascii(std::size_t count) const {
    std::vector<double> out;
    out.reserve(std::min<std::size_t>(count, e_.text.size() / 2 + 1));
    const char* p = e_.text.data();
    const char* end = p + e_.text.size();
    while (true) {
      while (p < end && (*p == ' ' || *p == '\n' || *p == '\r' || *p == '\t')) ++p;
      if (p >= end) break;
      const char* q = p;
      while (q < end && !(*q == ' ' || *q == '\n' || *q == '\r' || *q == '\t')) ++q;
      double v = 0;
      const auto [ptr, ec] = std::from_chars(p, q, v);
      if (ec == std::errc::result_out_of_range)
        v = *p == '-' ? -HUGE_VAL : HUGE_VAL;
      else if (ec != std::errc() || ptr != q)
        fail("expected a number, found '" + std::string(p, q) + "'");
      out.push_back(v);
      if (out.size() > count) break;
      p = q;
    }
    if (out.size() != count)
      fail("expected " + std::to_string(count) + " values, found " +
           (out.size() > count ? "more" : std::to_string(out.size())));
    return out;
  }

  uint64_t header_word(const std::vector<unsigned char>& h, std::size_t index) const {
    const std::size_t n = ctx_.header_size;
    unsigned char b[8] = {0};
    std::memcpy(b, h.data() + index * n, n);
    if (ctx_.little_endian != (std::endian::native == std::endian::little)) reverse_bytes(b, n);
    if (n == 4) {
      uint32_t v;
      std::memcpy(&v, b, 4);
      return v;
    }
    uint64_t v;
    std::memcpy(&v, b, 8);
    return v;
  }

  std::vector<unsigned char> read_block(ByteSource& src, std::size_t expected_bytes) const {
    std::vector<unsigned char> header;
    if (!src.read(ctx_.header_size, header)) fail("data ends inside its header");
    if (!ctx_.compressed) {
      const uint64_t n = header_word(header, 0);
      if (n != expected_bytes)
        fail("the data block holds " + std::to_string(n) + " bytes, expected " +
             std::to_string(expected_bytes));
      std::vector<unsigned char> data;
      data.reserve(expected_bytes);
      if (!src.read(expected_bytes, data))
        fail("truncated data: fewer than the " + std::to_string(n) + " bytes announced");
      return data;
    }
    // zlib: [blocks, block size, last block size (0: full), compressed size of each block].
    const uint64_t blocks = header_word(header, 0);
    if (blocks > ctx_.bytes.size())
      fail("the compression header claims " + std::to_string(blocks) + " blocks");
    if (!src.read(ctx_.header_size * (2 + blocks), header))
      fail("data ends inside its compression header");
    const uint64_t block_size = header_word(header, 1);
    const uint64_t last = header_word(header, 2);
    const uint64_t total = blocks == 0 ? 0 : (blocks - 1) * block_size + (last ? last : block_size);
    if (total != expected_bytes || (blocks > 0 && block_size == 0))
      fail("the compressed data holds " + std::to_string(total) + " bytes, expected " +
           std::to_string(expected_bytes));
    std::vector<unsigned char> out(expected_bytes);
    std::size_t written = 0;
    for (uint64_t k = 0; k < blocks; ++k) {
      const uint64_t csize = header_word(header, 3 + k);
      if (csize > ctx_.bytes.size())
        fail("compressed block " + std::to_string(k) + " is larger than the file");
      std::vector<unsigned char> comp;
      comp.reserve(csize);
      if (!src.read(csize, comp)) fail("truncated compressed block " + std::to_string(k));
      const uint64_t want = (k + 1 == blocks && last) ? last : block_size;
      uLongf got = static_cast<uLongf>(want);
      const int rc = uncompress(out.data() + written, &got, comp.data(), static_cast<uLong>(csize));
      if (rc != Z_OK || got != want)
        fail("zlib block " + std::to_string(k) + " does not decompress (" +
             (rc == Z_DATA_ERROR  ? std::string("corrupt data")
              : rc == Z_BUF_ERROR ? "wrong size"
                                  : "error " + std::to_string(rc)) +
             ")");
      written += static_cast<std::size_t>(want);
    }
    return out;
  }

  std::vector<unsigned char> read_appended(std::size_t expected_bytes) const {
    if (!ctx_.doc.appended_offset) fail("format=\"appended\" but the file has no <AppendedData>");
    const auto off = e_.number_attribute("offset");
    if (!off) fail("an appended DataArray needs an offset attribute");
    uint64_t offset = 0;
    const auto [p, ec] = std::from_chars(off->data(), off->data() + off->size(), offset);
    if (ec != std::errc() || p != off->data() + off->size())
      fail("bad offset '" + std::string(*off) + "'");
    const std::size_t start = *ctx_.doc.appended_offset;
    if (offset > ctx_.bytes.size() - start)
      fail("offset " + std::string(*off) + " lies beyond the end of the file");
    const char* base = ctx_.bytes.data() + start + offset;
    const std::size_t left = ctx_.bytes.size() - start - static_cast<std::size_t>(offset);
    if (ctx_.doc.appended_encoding == "base64") {
      ByteSource src{std::string_view(base, left)};
      return read_block(src, expected_bytes);
    }
    if (ctx_.doc.appended_encoding != "raw")
      fail("unknown AppendedData encoding '" + ctx_.doc.appended_encoding + "'",
           "use raw or base64");
    ByteSource src{base, left};
    return read_block(src, expected_bytes);
  }

  std::vector<double> convert(const std::vector<unsigned char>& raw, DataType t,
                              std::size_t count) const {
    std::vector<double> out(count);
    const bool swap = ctx_.little_endian != (std::endian::native == std::endian::little);
    for (std::size_t i = 0; i < count; ++i) {
      unsigned char b[8];
      std::memcpy(b, raw.data() + i * t.size, t.size);
      if (swap) reverse_bytes(b, t.size);
      double v = 0;
      switch (t.kind) {
        case Kind::kFloat:
          if (t.size == 4) {
            float f;
            std::memcpy(&f, b, 4);
            v = f;
          } else {
            std::memcpy(&v, b, 8);
          }
          break;
        case Kind::kInt:
          if (t.size == 1) {
            int8_t x;
            std::memcpy(&x, b, 1);
            v = x;
          } else if (t.size == 2) {
            int16_t x;
            std::memcpy(&x, b, 2);
            v = x;
          } else if (t.size == 4) {
            int32_t x;
            std::memcpy(&x, b, 4);
            v = x;
          } else {
            int64_t x;
            std::memcpy(&x, b, 8);
            v = static_cast<double>(x);
          }
          break;
        case Kind::kUInt:
          if (t.size == 1)
            v = b[0];
          else if (t.size == 2) {
            uint16_t x;
            std::memcpy(&x, b, 2);
            v = x;
          } else if (t.size == 4) {
            uint32_t x;
            std::memcpy(&x, b, 4);
            v = x;
          } else {
            uint64_t x;
            std::memcpy(&x, b, 8);
            v = static_cast<double>(x);
          }
          break;
      }
      out[i] = v;
    }
    return out;
  }
};

std::size_t count_attribute(const FileContext& ctx, const XmlElement& e, const char* key) {
  const auto s = e.number_attribute(key);
  if (!s)
    throw InputError(ctx.file, "<" + e.name + "> (line " + std::to_string(e.line) + ")",
                     std::string("missing attribute ") + key, "the file is not a valid .vtu");
  uint64_t v = 0;
  const auto [p, ec] = std::from_chars(s->data(), s->data() + s->size(), v);
  if (ec != std::errc() || p != s->data() + s->size())
    throw InputError(ctx.file, "<" + e.name + "> (line " + std::to_string(e.line) + ")",
                     std::string(key) + " must be a count, found '" + std::string(*s) + "'", "");
  // Each point or cell takes at least one byte of the file: refuse impossible counts before
  // allocating (a corrupt header must not become an out-of-memory kill).
  if (v > ctx.bytes.size())
    throw InputError(ctx.file, "<" + e.name + "> (line " + std::to_string(e.line) + ")",
                     std::string(key) + " = " + std::string(*s) + " is more than the file's " +
                         std::to_string(ctx.bytes.size()) + " bytes can hold",
                     "the file is truncated or its header is corrupt");
  return static_cast<std::size_t>(v);
}

const XmlElement* named_array(const XmlElement* parent, const std::string& name) {
  if (!parent) return nullptr;
  for (const XmlElement* a : parent->children_named("DataArray"))
    if (const std::string* n = a->attribute("Name"); n && *n == name) return a;
  return nullptr;
}

// The DataArrays of a piece's <PointData> or <CellData> (`section`), `tuples` each, appended to
// the arrays of the pieces before (`later_piece`: an array missing in an earlier piece cannot
// be completed and is dropped).
void read_piece_arrays(const FileContext& ctx, const XmlElement& piece, const char* section,
                       std::size_t tuples, bool later_piece, std::vector<VtkArray>& arrays,
                       std::string& active) {
  const XmlElement* data = piece.child(section);
  if (!data) return;
  if (const std::string* t = data->attribute("Tensors"); t && active.empty()) active = *t;
  for (const XmlElement* a : data->children_named("DataArray")) {
    const std::string* name = a->attribute("Name");
    VtkArray arr;
    arr.name = name ? *name : "unnamed";
    ArrayDecoder dec(ctx, *a, std::string(section) + " DataArray '" + arr.name + "'");
    arr.components = dec.components();
    const auto values = dec.decode(tuples * static_cast<std::size_t>(arr.components));
    VtkArray* existing = nullptr;
    for (VtkArray& e : arrays)
      if (e.name == arr.name) existing = &e;
    if (existing) {
      existing->values.insert(existing->values.end(), values.begin(), values.end());
    } else if (!later_piece) {
      arr.values = values;
      arrays.push_back(std::move(arr));
    }
  }
}

// One block of cells (`n` of them): connectivity and offsets, and either a types array or
// one type for all (a .vtp's Polys, Strips, Lines, Verts). Appends the triangles, numbering the
// cells from ds.cells + first.
void append_cells(const FileContext& ctx, const XmlElement& block, std::size_t n,
                  const XmlElement* types, int fixed_type, std::size_t base, std::size_t first,
                  VtkDataset& ds) {
  const XmlElement* conn = named_array(&block, "connectivity");
  const XmlElement* offs = named_array(&block, "offsets");
  if (!conn || !offs)
    throw InputError(ctx.file, "<" + block.name + "> (line " + std::to_string(block.line) + ")",
                     "missing connectivity or offsets DataArray", "the file is not valid VTK XML");
  const auto offsets = ArrayDecoder(ctx, *offs, "DataArray 'offsets'").decode(n);
  const auto type_ids = types ? ArrayDecoder(ctx, *types, "DataArray 'types'").decode(n)
                              : std::vector<double>(n, fixed_type);
  const double last = n ? offsets.back() : 0.0;
  if (!(last >= 0) || last > static_cast<double>(ctx.bytes.size()))
    ArrayDecoder(ctx, *offs, "DataArray 'offsets'")
        .fail("the last offset " + std::to_string(last) + " is impossible");
  const auto ids =
      ArrayDecoder(ctx, *conn, "DataArray 'connectivity'").decode(static_cast<std::size_t>(last));
  const std::size_t n_points = ds.points.size() - base;
  double prev = 0;
  for (std::size_t c = 0; c < n; ++c) {
    const double size = offsets[c] - prev;
    if (!(type_ids[c] >= 0 && type_ids[c] <= 255))  // VTK cell types are bytes
      throw InputError(ctx.file, "cell " + std::to_string(first + c),
                       "cell type " + std::to_string(type_ids[c]) + " is not a VTK cell type",
                       "the file is corrupt");
    const int type = static_cast<int>(type_ids[c]);
    const std::string cell = "cell " + std::to_string(first + c);
    if (size < 0) throw InputError(ctx.file, cell, "offsets decrease", "the file is corrupt");
    std::vector<uint32_t> nodes;
    for (std::size_t j = 0; j < static_cast<std::size_t>(size); ++j) {
      const std::size_t at = static_cast<std::size_t>(prev) + j;
      if (at >= ids.size())
        throw InputError(ctx.file, cell, "offsets run past the connectivity",
                         "the file is corrupt");
      const double id = ids[at];
      if (!(id >= 0 && id < static_cast<double>(n_points)))
        throw InputError(ctx.file, cell, "point id " + std::to_string(id) + " out of range",
                         "the file is corrupt");
      nodes.push_back(static_cast<uint32_t>(base + static_cast<std::size_t>(id)));
    }
    add_vtk_cell(type, nodes, ds.cells + first + c, ctx.file, cell, ds);
    prev = offsets[c];
  }
}

// The cells of a piece: an UnstructuredGrid's <Cells>, or a PolyData's <Verts>, <Lines>,
// <Polys>, <Strips> — in that order, VTK's cell numbering for cell data. Returns their count.
std::size_t read_cells(const FileContext& ctx, const XmlElement& piece, std::size_t base,
                       VtkDataset& ds) {
  const auto where = [&](const std::string& what) {
    return "<Piece> (line " + std::to_string(piece.line) + "): " + what;
  };
  if (!ctx.poly_data) {
    const std::size_t n = count_attribute(ctx, piece, "NumberOfCells");
    const XmlElement* cells = piece.child("Cells");
    const XmlElement* types = named_array(cells, "types");
    if (!cells || !types)
      throw InputError(ctx.file, where("Cells"), "missing connectivity, offsets or types DataArray",
                       "the file is not a valid .vtu");
    append_cells(ctx, *cells, n, types, 0, base, 0, ds);
    return n;
  }
  static const struct {
    const char* section;
    const char* count;
    int type;
  } blocks[] = {{"Verts", "NumberOfVerts", 2},
                {"Lines", "NumberOfLines", 4},
                {"Polys", "NumberOfPolys", 7},
                {"Strips", "NumberOfStrips", 6}};
  std::size_t total = 0;
  for (const auto& b : blocks) {
    const std::size_t n = piece.attribute(b.count) ? count_attribute(ctx, piece, b.count) : 0;
    if (n == 0) continue;
    const XmlElement* block = piece.child(b.section);
    if (!block)
      throw InputError(ctx.file, where(b.section),
                       std::string(b.count) + " is " + std::to_string(n) + " but there is no <" +
                           b.section + ">",
                       "the file is not a valid .vtp");
    append_cells(ctx, *block, n, nullptr, b.type, base, total, ds);
    total += n;
  }
  return total;
}

void read_piece(const FileContext& ctx, const XmlElement& piece, VtkDataset& ds) {
  const std::size_t n_points = count_attribute(ctx, piece, "NumberOfPoints");
  const std::size_t base = ds.points.size();
  const std::size_t triangles_before = ds.triangles.size();
  const auto where = [&](const std::string& what) {
    return "<Piece> (line " + std::to_string(piece.line) + "): " + what;
  };

  const XmlElement* points = piece.child("Points");
  const XmlElement* parr = points ? points->child("DataArray") : nullptr;
  if (!parr)
    throw InputError(ctx.file, where("Points"), "missing <Points><DataArray>",
                     "the file is not a valid .vtu");
  ArrayDecoder pdec(ctx, *parr, "Points DataArray");
  if (pdec.components() != 3) pdec.fail("Points need 3 components");
  const auto xyz = pdec.decode(3 * n_points);
  for (std::size_t i = 0; i < n_points; ++i)
    ds.points.push_back({xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]});

  const std::size_t n_cells = read_cells(ctx, piece, base, ds);
  ds.cells += n_cells;

  read_piece_arrays(ctx, piece, "PointData", n_points, base > 0, ds.point_arrays,
                    ds.active_tensors);
  // One tuple per cell, in cell order (triangle_cell maps the triangles back).
  read_piece_arrays(ctx, piece, "CellData", n_cells, triangles_before > 0, ds.cell_arrays,
                    ds.active_cell_tensors);
}

}  // namespace

VtkDataset read_vtu(const std::vector<char>& bytes, const std::string& file) {
  const XmlDocument doc = parse_xml(bytes, file);
  const XmlElement& root = *doc.root;
  const auto fail_root = [&](const std::string& what, const std::string& fix) {
    throw InputError(file, "<VTKFile> (line " + std::to_string(root.line) + ")", what, fix);
  };
  if (root.name != "VTKFile")
    fail_root("the root element is <" + root.name + ">, expected <VTKFile>", "give a VTK XML file");
  const std::string* type = root.attribute("type");
  if (!type || (*type != "UnstructuredGrid" && *type != "PolyData"))
    fail_root("expected type=\"UnstructuredGrid\" or \"PolyData\", found \"" +
                  (type ? *type : std::string()) + "\"",
              "save the data as .vtu or .vtp (ParaView: Triangulate or Tetrahedralize, then a "
              "Slice, makes one of a structured grid)");
  FileContext ctx{bytes, file, doc};
  ctx.poly_data = *type == "PolyData";
  if (const std::string* bo = root.attribute("byte_order")) {
    if (*bo == "BigEndian")
      ctx.little_endian = false;
    else if (*bo != "LittleEndian")
      fail_root("unknown byte_order '" + *bo + "'", "use LittleEndian or BigEndian");
  }
  if (const std::string* ht = root.attribute("header_type")) {
    if (*ht == "UInt64")
      ctx.header_size = 8;
    else if (*ht != "UInt32")
      fail_root("unsupported header_type '" + *ht + "'", "use UInt32 or UInt64");
  }
  if (const std::string* comp = root.attribute("compressor")) {
    if (*comp == "vtkZLibDataCompressor")
      ctx.compressed = true;
    else if (!comp->empty())
      fail_root("unsupported compressor '" + *comp + "'",
                "write the file with vtkZLibDataCompressor or without compression");
  }
  const XmlElement* grid = root.child(*type);
  if (!grid) fail_root("missing <" + *type + ">", "the file is not a valid .vtu or .vtp");
  const auto pieces = grid->children_named("Piece");
  if (pieces.empty()) fail_root("the grid has no <Piece>", "the file is not a valid .vtu");

  VtkDataset ds;
  for (const XmlElement* piece : pieces) read_piece(ctx, *piece, ds);
  if (const XmlElement* fd = grid->child("FieldData")) {
    for (const XmlElement* a : fd->children_named("DataArray")) {
      const std::string* name = a->attribute("Name");
      VtkArray arr;
      arr.name = name ? *name : "unnamed";
      ArrayDecoder dec(ctx, *a, "FieldData DataArray '" + arr.name + "'");
      arr.components = dec.components();
      const std::string* t = a->attribute("type");
      if (t && *t == "String") {
        // A string named like a unit ("unit", "units", "stress_unit"), written by VTK as ASCII
        // codes ending in 0, is the stress unit; other strings carry nothing we use.
        std::string lower = arr.name;
        for (char& ch : lower) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
        const std::string* format = a->attribute("format");
        if ((lower == "unit" || lower == "units" || lower == "stress_unit") &&
            (!format || *format == "ascii")) {
          std::string unit;
          const std::string_view text = a->text;
          std::size_t i = 0;
          while (i < text.size() && unit.size() < 64) {
            while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
            int code = 0;
            const auto [end, ec] =
                std::from_chars(text.data() + i, text.data() + text.size(), code);
            if (ec != std::errc() || code <= 0 || code > 126) break;
            if (code >= 32) unit.push_back(static_cast<char>(code));
            i = static_cast<std::size_t>(end - text.data());
          }
          ds.unit = unit;
        }
        continue;
      }
      const std::size_t tuples = count_attribute(ctx, *a, "NumberOfTuples");
      arr.values = dec.decode(tuples * static_cast<std::size_t>(arr.components));
      ds.field_arrays.push_back(std::move(arr));
    }
  }
  return ds;
}

}  // namespace tl
