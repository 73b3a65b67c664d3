#include "core/atomic_file.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>

#include "core/error.h"

namespace tl {

std::string temporary_name_for(const std::string& path) {
  return path + ".tmp-" + std::to_string(::getpid());
}

std::string temporary_name_keeping_extension(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
    return temporary_name_for(path);
  return path.substr(0, dot) + ".tmp-" + std::to_string(::getpid()) + path.substr(dot);
}

namespace {

bool ends_with_png(const std::string& path) {
  if (path.size() < 4) return false;
  std::string ext = path.substr(path.size() - 4);
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".png";
}

// A PNG ends with its IEND chunk (length 0, "IEND", its CRC): a file cut short — a full disk,
// a file size limit — does not. OpenImageIO's PNG writer does not report such write errors
// (its close() succeeds), so the file itself is checked before it takes the final name.
void check_png_is_whole(const std::string& temporary, const std::string& final_path) {
  static const unsigned char kEnd[12] = {0, 0, 0, 0, 'I', 'E', 'N', 'D', 0xAE, 0x42, 0x60, 0x82};
  std::ifstream in(temporary, std::ios::binary | std::ios::ate);
  const std::streamoff size = in ? static_cast<std::streamoff>(in.tellg()) : -1;
  unsigned char tail[12] = {};
  bool whole = size >= 12;
  if (whole) {
    in.seekg(size - 12);
    whole = static_cast<bool>(in.read(reinterpret_cast<char*>(tail), 12)) &&
            std::equal(tail, tail + 12, kEnd);
  }
  if (whole) return;
  std::remove(temporary.c_str());
  throw InputError(final_path, "",
                   "the PNG was not written whole (" +
                       std::to_string(std::max<std::streamoff>(size, 0)) +
                       " bytes, no end chunk): the disk is full or a file size limit was hit",
                   "free disk space (or raise the limit) and write it again; the previous file "
                   "is left as it was");
}

}  // namespace

void commit_temporary(const std::string& temporary, const std::string& final_path) {
  if (ends_with_png(final_path)) check_png_is_whole(temporary, final_path);
  if (std::rename(temporary.c_str(), final_path.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    std::remove(temporary.c_str());
    throw InputError(final_path, "", "cannot rename the finished output into place: " + reason,
                     "check that the folder is writable");
  }
}

void write_file_atomically(const std::string& path,
                           const std::function<void(std::ostream&)>& write) {
  const std::string temporary = temporary_name_for(path);
  {
    std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
    if (!out) {
      throw InputError(path, "", std::string("cannot open for writing: ") + std::strerror(errno),
                       "check that the folder exists and is writable");
    }
    try {
      write(out);
      out.close();
    } catch (...) {
      out.close();
      std::remove(temporary.c_str());
      throw;
    }
    if (!out) {
      std::remove(temporary.c_str());
      throw InputError(path, "", "writing failed (disk full or quota exceeded?)",
                       "free some space or choose another output folder");
    }
  }
  commit_temporary(temporary, path);
}

}  // namespace tl
