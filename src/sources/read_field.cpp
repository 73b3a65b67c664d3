#include "sources/read_field.h"

#include <cstring>
#include <filesystem>
#include <string_view>

#include "core/check.h"
#include "core/error.h"
#include "core/input_file.h"
#include "sources/byte_reader.h"
#include "sources/exodus_reader.h"
#include "sources/pvd_reader.h"
#include "sources/pvtu_reader.h"
#include "sources/time_steps.h"
#include "sources/vtk_legacy_reader.h"
#include "sources/vtu_reader.h"
#include "sources/xdmf_reader.h"

namespace tl {
namespace {

namespace fs = std::filesystem;

enum class Format { kLegacy, kVtkXml, kParallel, kCollection, kXdmf, kHdf5, kNetCdf, kUnknown };

// The byte after a UTF-8 byte order mark and leading blanks.
std::size_t content_start(const std::vector<char>& bytes) {
  std::size_t start = 0;
  if (bytes.size() >= 3 && static_cast<unsigned char>(bytes[0]) == 0xEF &&
      static_cast<unsigned char>(bytes[1]) == 0xBB && static_cast<unsigned char>(bytes[2]) == 0xBF)
    start = 3;
  while (start < bytes.size() && (bytes[start] == ' ' || bytes[start] == '\n' ||
                                  bytes[start] == '\r' || bytes[start] == '\t'))
    ++start;
  return start;
}

// The root element's name and, for <VTKFile>, its type — from the first kilobytes.
Format xml_format(std::string_view head) {
  std::size_t at = 0;
  while ((at = head.find('<', at)) != std::string_view::npos) {
    if (head.substr(at, 2) == "<?" || head.substr(at, 2) == "<!") {
      ++at;
      continue;
    }
    if (head.substr(at, 5) == "<Xdmf") return Format::kXdmf;
    if (head.substr(at, 8) != "<VTKFile") return Format::kUnknown;
    const std::string_view tag = head.substr(at, head.find('>', at) - at);
    const auto type_is = [&](const char* type) {  // type="…" or type='…'
      for (const char quote : {'"', '\''})
        if (tag.find(quote + std::string(type) + quote) != std::string_view::npos) return true;
      return false;
    };
    if (type_is("Collection")) return Format::kCollection;
    if (type_is("PUnstructuredGrid") || type_is("PPolyData")) return Format::kParallel;
    return Format::kVtkXml;
  }
  return Format::kUnknown;
}

Format detect_format(const std::vector<char>& bytes) {
  const std::size_t start = content_start(bytes);
  const std::string_view head(bytes.data() + start,
                              std::min<std::size_t>(bytes.size() - start, 4096));
  if (head.substr(0, 5) == "# vtk") return Format::kLegacy;
  if (head.substr(0, 1) == "<") return xml_format(head);
  if (bytes.size() >= 8 && std::memcmp(bytes.data(), "\x89HDF\r\n\x1a\n", 8) == 0)
    return Format::kHdf5;
  if (bytes.size() >= 4 && std::memcmp(bytes.data(), "CDF", 3) == 0) return Format::kNetCdf;
  return Format::kUnknown;
}

bool exodus_extension(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".e" || ext == ".exo" || ext == ".ex2" || ext == ".exii" || ext == ".gen" ||
         ext == ".g";
}

// dolfinx writes stress.xdmf + stress.h5; a user who gives the .h5 is told which .xdmf to give.
[[noreturn]] void refuse_bare_hdf5(const std::string& path) {
  std::string beside;
  std::error_code ec;
  for (const auto& entry : fs::directory_iterator(
           fs::path(path).parent_path().empty() ? fs::path(".") : fs::path(path).parent_path(),
           ec)) {
    if (entry.path().extension() == ".xdmf" || entry.path().extension() == ".xmf")
      beside += (beside.empty() ? "" : ", ") + entry.path().filename().string();
  }
  throw InputError(path, "byte 0",
                   "an HDF5 file: it holds an XDMF file's heavy data (dolfinx, meshio), not the "
                   "mesh's description",
                   beside.empty() ? "give the .xdmf file that names it"
                                  : "give the .xdmf file that names it (here: " + beside + ")");
}

VtkDataset read_dataset(const std::string& path, const ReadOptions& options, int depth);

// Enough of a file's start to tell its format (a byte-order mark and leading white space, then
// the first kilobytes that detect_format looks at).
constexpr std::size_t kSniffBytes = 8192;

[[noreturn]] void refuse_unknown_format(const std::string& path, bool empty) {
  throw InputError(path, "byte 0",
                   empty ? "the file is empty"
                         : "not a format tensorloom reads (legacy VTK, VTK XML .vtu/.vtp/"
                           ".pvtu/.pvd, XDMF, Exodus II)",
                   "give a .vtk, .vtu, .vtp, .pvtu, .pvd, .xdmf or .exo file");
}

// A .pvd: the chosen step's files, read and joined (one part each).
VtkDataset read_collection(const std::vector<char>& bytes, const std::string& path,
                           const ReadOptions& options, int depth) {
  const std::vector<CollectionStep> steps = read_pvd(bytes, path);
  std::vector<double> times;
  for (const CollectionStep& s : steps) times.push_back(s.time);
  const std::size_t chosen = pick_time_step(times, options.time, path);
  std::vector<VtkDataset> parts;
  for (const std::string& file : steps[chosen].files) {
    try {
      parts.push_back(read_dataset(file, options, depth + 1));
    } catch (const InputError&) {
      throw;
    } catch (const std::exception& e) {
      throw InputError(path, "t = " + std::to_string(times[chosen]),
                       "cannot read " + file + ", which the collection names: " + e.what(),
                       "keep the collection's files beside it");
    }
  }
  VtkDataset ds =
      parts.size() == 1 ? std::move(parts.front()) : merge_pieces(std::move(parts), path);
  ds.notes.insert(ds.notes.begin(),
                  time_step_note(times, chosen, options.time) + ", from " +
                      fs::path(steps[chosen].files.front()).filename().string() +
                      (steps[chosen].files.size() > 1 ? " and its other parts" : ""));
  return ds;
}

VtkDataset read_dataset(const std::string& path, const ReadOptions& options, int depth) {
  if (depth > 4)
    throw InputError(path, "",
                     "collections nested more than four deep (a collection that names "
                     "itself?)",
                     "name the dataset files in the collection");
  // Judged by its first bytes before it is read whole (a 5 GB file that is not a field is
  // refused at once; an Exodus file is read by the NetCDF library, not from these bytes).
  const std::vector<char> head = read_file_head(path, kSniffBytes);
  const Format format = detect_format(head);
  if (format == Format::kHdf5) {
    if (exodus_extension(path)) return read_exodus(path, options.time);
    refuse_bare_hdf5(path);
  }
  if (format == Format::kNetCdf) return read_exodus(path, options.time);
  if (format == Format::kUnknown) refuse_unknown_format(path, head.empty());
  const std::vector<char> bytes = read_file_bytes(path, options.max_input_bytes);
  switch (format) {
    case Format::kLegacy:
      return read_vtk_legacy(bytes, path);
    case Format::kVtkXml:
      return read_vtu(bytes, path);
    case Format::kParallel:
      return read_pvtu(bytes, path, [&](const std::string& piece) {
        return read_file_bytes(piece, options.max_input_bytes);
      });
    case Format::kCollection:
      return read_collection(bytes, path, options, depth);
    case Format::kXdmf:
      return read_xdmf(bytes, path, options.time);
    default:
      break;
  }
  TL_CHECK(false, "every format detected is read above");
}

}  // namespace

TensorField2 read_tensor_field(const std::string& path, const ReadOptions& options) {
  VtkDataset ds = read_dataset(path, options, 0);
  if (options.cut) ds = cut_solid(ds, *options.cut, path);
  return to_tensor_field(std::move(ds), path, options.tensor_array, options.components);
}

}  // namespace tl
