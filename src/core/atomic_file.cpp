#include "core/atomic_file.h"

#include <unistd.h>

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

void commit_temporary(const std::string& temporary, const std::string& final_path) {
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
