#include "sources/vtu_writer.h"

#include <algorithm>
#include <bit>
#include <cstring>
#include <sstream>

#include "core/atomic_file.h"
#include "field/eigen2.h"
#include "field/invariants.h"

namespace tl {
namespace {

// One array of the appended block: its XML description and its bytes.
struct Block {
  std::string xml_head;  // "<DataArray ... offset=\""; the writer appends the offset
  std::vector<char> bytes;
};

template <typename T>
Block make_block(const std::string& attrs, const std::vector<T>& values) {
  Block b;
  b.xml_head = "<DataArray " + attrs + " format=\"appended\" offset=\"";
  const uint64_t n = values.size() * sizeof(T);
  b.bytes.resize(8 + n);
  std::memcpy(b.bytes.data(), &n, 8);
  if (n) std::memcpy(b.bytes.data() + 8, values.data(), n);
  return b;
}

std::string escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '&')
      out += "&amp;";
    else if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '"')
      out += "&quot;";
    else
      out += c;
  }
  return out;
}

}  // namespace

void write_vtu(const TensorField2& field, const std::string& path, const VtuWriteOptions& options) {
  static_assert(std::endian::native == std::endian::little,
                "the writer assumes a little-endian host");
  const std::size_t n = field.mesh.points.size();
  const std::size_t m = field.mesh.triangles.size();

  std::vector<double> xyz(3 * n), tensor(9 * n), tensor2d(3 * n), eig(2 * n), major(3 * n), tau(n),
      taur(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 p = field.mesh.points[i];
    const SymTensor2& t = field.tensors[i];
    const Eigen2 e = eigen_decompose(t);
    const Invariants inv = compute_invariants(e, options.relative_shear_constant);
    xyz[3 * i] = p.x, xyz[3 * i + 1] = p.y, xyz[3 * i + 2] = 0;
    const double m9[9] = {t.xx, t.xy, 0, t.xy, t.yy, 0, 0, 0, 0};
    std::copy(m9, m9 + 9, tensor.begin() + 9 * static_cast<std::ptrdiff_t>(i));
    tensor2d[3 * i] = t.xx, tensor2d[3 * i + 1] = t.yy, tensor2d[3 * i + 2] = t.xy;
    eig[2 * i] = e.lambda1, eig[2 * i + 1] = e.lambda2;
    major[3 * i] = e.major.x, major[3 * i + 1] = e.major.y, major[3 * i + 2] = 0;
    tau[i] = inv.tau, taur[i] = inv.tau_r;
  }
  std::vector<int64_t> connectivity(3 * m), offsets(m);
  std::vector<uint8_t> types(m, 5);  // VTK_TRIANGLE
  for (std::size_t c = 0; c < m; ++c) {
    for (int j = 0; j < 3; ++j) connectivity[3 * c + j] = field.mesh.triangles[c][j];
    offsets[c] = static_cast<int64_t>(3 * (c + 1));
  }

  std::vector<Block> field_blocks;
  const PlaneFrame& f = field.frame;
  const std::vector<double> frame = {f.origin.x, f.origin.y, f.origin.z, f.e1.x, f.e1.y,
                                     f.e1.z,     f.e2.x,     f.e2.y,     f.e2.z};
  bool frame_in_metadata = false;
  for (const FieldMetadata& md : field.metadata) {
    frame_in_metadata |= md.name == "tensorloom.plane_frame";
    const std::size_t tuples =
        md.values.size() / static_cast<std::size_t>(std::max(1, md.components));
    field_blocks.push_back(make_block(
        "type=\"Float64\" Name=\"" + escape(md.name) + "\" NumberOfComponents=\"" +
            std::to_string(md.components) + "\" NumberOfTuples=\"" + std::to_string(tuples) + "\"",
        md.values));
  }
  if (!frame_in_metadata)
    field_blocks.push_back(
        make_block("type=\"Float64\" Name=\"tensorloom.plane_frame\" NumberOfComponents=\"3\" "
                   "NumberOfTuples=\"3\"",
                   frame));

  std::vector<Block> point_blocks = {
      make_block("type=\"Float64\" Name=\"tensor\" NumberOfComponents=\"9\"", tensor),
      make_block("type=\"Float64\" Name=\"tensor2d\" NumberOfComponents=\"3\"", tensor2d),
      make_block("type=\"Float64\" Name=\"eigenvalues\" NumberOfComponents=\"2\"", eig),
      make_block("type=\"Float64\" Name=\"major\" NumberOfComponents=\"3\"", major),
      make_block("type=\"Float64\" Name=\"tau\"", tau),
      make_block("type=\"Float64\" Name=\"tauR\"", taur),
  };
  Block points = make_block("type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\"", xyz);
  std::vector<Block> cell_blocks = {
      make_block("type=\"Int64\" Name=\"connectivity\"", connectivity),
      make_block("type=\"Int64\" Name=\"offsets\"", offsets),
      make_block("type=\"UInt8\" Name=\"types\"", types),
  };

  uint64_t offset = 0;
  const auto place = [&](std::ostringstream& xml, const Block& b) {
    xml << "        " << b.xml_head << offset << "\"/>\n";
    offset += b.bytes.size();
  };
  std::ostringstream xml;
  xml << "<?xml version=\"1.0\"?>\n"
      << "<!-- written by tensorloom from " << escape(field.origin) << " -->\n"
      << "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
         "header_type=\"UInt64\">\n"
      << "  <UnstructuredGrid>\n"
      << "    <FieldData>\n";
  for (const Block& b : field_blocks) place(xml, b);
  xml << "    </FieldData>\n"
      << "    <Piece NumberOfPoints=\"" << n << "\" NumberOfCells=\"" << m << "\">\n"
      << "      <PointData Tensors=\"tensor\" Scalars=\"tauR\">\n";
  for (const Block& b : point_blocks) place(xml, b);
  xml << "      </PointData>\n      <Points>\n";
  place(xml, points);
  xml << "      </Points>\n      <Cells>\n";
  for (const Block& b : cell_blocks) place(xml, b);
  xml << "      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n"
      << "  <AppendedData encoding=\"raw\">\n   _";

  write_file_atomically(path, [&](std::ostream& out) {
    const std::string head = xml.str();
    out.write(head.data(), static_cast<std::streamsize>(head.size()));
    for (const auto* group : {&field_blocks, &point_blocks}) {
      for (const Block& b : *group)
        out.write(b.bytes.data(), static_cast<std::streamsize>(b.bytes.size()));
    }
    out.write(points.bytes.data(), static_cast<std::streamsize>(points.bytes.size()));
    for (const Block& b : cell_blocks)
      out.write(b.bytes.data(), static_cast<std::streamsize>(b.bytes.size()));
    out << "\n  </AppendedData>\n</VTKFile>\n";
  });
}

}  // namespace tl
