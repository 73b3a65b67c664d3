#include "sources/read_field.h"

#include <cstring>

#include "core/error.h"
#include "sources/byte_reader.h"
#include "sources/pvtu_reader.h"
#include "sources/vtk_legacy_reader.h"
#include "sources/vtu_reader.h"

namespace tl {

TensorField2 read_tensor_field(const std::string& path, const ReadOptions& options) {
  const std::vector<char> bytes = read_file_bytes(path, options.max_input_bytes);
  std::size_t start = 0;
  if (bytes.size() >= 3 && static_cast<unsigned char>(bytes[0]) == 0xEF &&
      static_cast<unsigned char>(bytes[1]) == 0xBB && static_cast<unsigned char>(bytes[2]) == 0xBF)
    start = 3;  // UTF-8 byte order mark
  while (start < bytes.size() && (bytes[start] == ' ' || bytes[start] == '\n' ||
                                  bytes[start] == '\r' || bytes[start] == '\t'))
    ++start;
  const auto starts_with = [&](const char* s) {
    const std::size_t n = std::strlen(s);
    return bytes.size() - start >= n && std::memcmp(bytes.data() + start, s, n) == 0;
  };
  if (starts_with("# vtk"))
    return to_tensor_field(read_vtk_legacy(bytes, path), path, options.tensor_array,
                           options.components);
  if ((starts_with("<?xml") || starts_with("<VTKFile")) && looks_like_pvtu(bytes))
    return to_tensor_field(read_pvtu(bytes, path,
                                     [&](const std::string& piece) {
                                       return read_file_bytes(piece, options.max_input_bytes);
                                     }),
                           path, options.tensor_array, options.components);
  if (starts_with("<?xml") || starts_with("<VTKFile"))
    return to_tensor_field(read_vtu(bytes, path), path, options.tensor_array, options.components);
  throw InputError(path, "byte 0",
                   bytes.empty() ? "the file is empty"
                                 : "neither a legacy VTK file ('# vtk ...') nor a VTK XML file",
                   "give a .vtk, .vtu or .pvtu file");
}

}  // namespace tl
