// pvtu_reader.h — parallel VTK unstructured grids: a .pvtu names its pieces, each a .vtu.
//
// Parallel FEM codes write one .vtu per process and a .pvtu that lists them
// (<PUnstructuredGrid><Piece Source="…"/>…); ParaView's .pvtp does the same for .vtp pieces. The
// pieces are read (paths relative to the .pvtu), concatenated — points, triangles, point and cell
// arrays (an array is kept when every piece has it), cell numbering. The points the pieces share
// on their boundaries (the same node, written by two processes) are welded by validation, as
// every coincident point is (field/mesh_repair.h). The dataset's notes say how many pieces were
// merged; validation's, how many points were welded.
//
//   read_pvtu(bytes, "run/out.pvtu", [](const std::string& path) { return file_bytes(path); })
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "sources/vtk_dataset.h"

namespace tl {

using PieceLoader = std::function<std::vector<char>(const std::string& path)>;

// Throws InputError naming the .pvtu (or the piece) and the place.
VtkDataset read_pvtu(const std::vector<char>& bytes, const std::string& file,
                     const PieceLoader& load_piece);

// Merges `pieces` into one dataset (as described above); also a .pvd step's or an XDMF
// collection's parts.
VtkDataset merge_pieces(std::vector<VtkDataset> pieces, const std::string& file);

// True when the XML's root says PUnstructuredGrid or PPolyData (looked for in the first kilobytes).
bool looks_like_pvtu(const std::vector<char>& bytes);

}  // namespace tl
