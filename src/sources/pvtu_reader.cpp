#include "sources/pvtu_reader.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string_view>

#include "core/error.h"
#include "sources/vtu_reader.h"
#include "sources/xml_lite.h"

namespace tl {
namespace {

const VtkArray* find_array(const std::vector<VtkArray>& arrays, const std::string& name) {
  for (const VtkArray& a : arrays)
    if (a.name == name) return &a;
  return nullptr;
}

// The arrays every piece has (same name and components), concatenated in piece order.
std::vector<VtkArray> common_arrays(const std::vector<VtkDataset>& pieces,
                                    std::vector<VtkArray> VtkDataset::*member) {
  std::vector<VtkArray> out;
  for (const VtkArray& first : pieces.front().*member) {
    VtkArray merged{first.name, first.components, {}};
    bool everywhere = true;
    for (const VtkDataset& p : pieces) {
      const VtkArray* a = find_array(p.*member, first.name);
      if (!a || a->components != first.components) {
        everywhere = false;
        break;
      }
      merged.values.insert(merged.values.end(), a->values.begin(), a->values.end());
    }
    if (everywhere) out.push_back(std::move(merged));
  }
  return out;
}

}  // namespace

bool looks_like_pvtu(const std::vector<char>& bytes) {
  const std::string_view head(bytes.data(), std::min<std::size_t>(bytes.size(), 4096));
  return head.find("PUnstructuredGrid") != std::string_view::npos ||
         head.find("PPolyData") != std::string_view::npos;
}

VtkDataset merge_pieces(std::vector<VtkDataset> pieces, const std::string& file) {
  VtkDataset ds;
  if (pieces.empty()) return ds;
  ds.point_arrays = common_arrays(pieces, &VtkDataset::point_arrays);
  ds.cell_arrays = common_arrays(pieces, &VtkDataset::cell_arrays);
  ds.field_arrays = pieces.front().field_arrays;
  ds.unit = pieces.front().unit;
  ds.active_tensors = pieces.front().active_tensors;
  ds.active_cell_tensors = pieces.front().active_cell_tensors;
  for (const VtkDataset& p : pieces) {
    const auto base = static_cast<uint32_t>(ds.points.size());
    const auto cell_base = static_cast<uint32_t>(ds.cells);
    ds.points.insert(ds.points.end(), p.points.begin(), p.points.end());
    for (std::size_t t = 0; t < p.triangles.size(); ++t) {
      const auto& tri = p.triangles[t];
      ds.triangles.push_back({tri[0] + base, tri[1] + base, tri[2] + base});
      ds.triangle_cell.push_back(
          cell_base + (p.triangle_cell.empty() ? static_cast<uint32_t>(t) : p.triangle_cell[t]));
    }
    for (VtkDataset::SolidCell c : p.solids) {
      for (uint32_t& v : c.v) v += base;
      c.cell += cell_base;
      ds.solids.push_back(c);
    }
    ds.cells += p.triangle_cell.empty() ? p.triangles.size() : p.cells;
    ds.skipped_cells += p.skipped_cells;
  }

  // The points the pieces share are welded by validation with every other coincident point
  // (field/mesh_repair.h), which counts them.
  if (pieces.size() > 1)
    ds.notes.push_back(std::to_string(pieces.size()) + " pieces of " + file + " merged");
  return ds;
}

VtkDataset read_pvtu(const std::vector<char>& bytes, const std::string& file,
                     const PieceLoader& load_piece) {
  const XmlDocument doc = parse_xml(bytes, file);
  const XmlElement& root = *doc.root;
  const std::string where = "<VTKFile> (line " + std::to_string(root.line) + ")";
  const std::string* type = root.attribute("type");
  const bool poly = type && *type == "PPolyData";  // ParaView's .pvtp: pieces are .vtp
  if (root.name != "VTKFile" || !type || (*type != "PUnstructuredGrid" && !poly))
    throw InputError(file, where,
                     "not a parallel unstructured grid or polydata (type=\"PUnstructuredGrid\" "
                     "or \"PPolyData\")",
                     "give a .pvtu or .pvtp file");
  const XmlElement* grid = root.child(*type);
  if (!grid)
    throw InputError(file, where, "missing <" + *type + ">", "the file is not a .pvtu or .pvtp");
  const auto entries = grid->children_named("Piece");
  if (entries.empty()) throw InputError(file, where, "the grid lists no <Piece>", "");
  constexpr std::size_t kMaxPieces = 65536;
  if (entries.size() > kMaxPieces)
    throw InputError(file, where, std::to_string(entries.size()) + " pieces", "merge them first");
  std::vector<VtkDataset> pieces;
  const std::filesystem::path dir = std::filesystem::path(file).parent_path();
  for (const XmlElement* e : entries) {
    const std::string* source = e->attribute("Source");
    const std::string at = "<Piece> (line " + std::to_string(e->line) + ")";
    if (!source || source->empty())
      throw InputError(file, at, "a piece without Source", "name each piece's .vtu file");
    const std::string path = (dir / *source).lexically_normal().string();
    std::vector<char> piece;
    try {
      piece = load_piece(path);
    } catch (const InputError&) {
      throw;
    } catch (const std::exception& ex) {
      throw InputError(file, at, "cannot read the piece " + path + ": " + ex.what(),
                       "keep the pieces beside the .pvtu");
    }
    if (looks_like_pvtu(piece))
      throw InputError(path, "", "a piece is itself a parallel file",
                       "pieces are .vtu or .vtp files");
    pieces.push_back(read_vtu(piece, path));
  }
  return merge_pieces(std::move(pieces), file);
}

}  // namespace tl
