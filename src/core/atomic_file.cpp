#include "core/atomic_file.h"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <set>
#include <utility>
#include <vector>

#include "core/check.h"
#include "core/error.h"
#include "core/interrupt.h"

namespace tl {

namespace {

// The temporaries not yet renamed, and the renames a DeferredCommits holds back. Never
// destroyed: the signal thread may use it while main's static destructors run.
struct TemporaryRegistry {
  std::mutex mutex;
  std::set<std::string> temporaries;
  bool deferring = false;
  std::vector<std::pair<std::string, std::string>> queued;  // (temporary, final)
};

TemporaryRegistry& registry() {
  static TemporaryRegistry* r = new TemporaryRegistry;
  return *r;
}

std::string registered(std::string temporary) {
  TemporaryRegistry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  r.temporaries.insert(temporary);
  return temporary;
}

// Removes a temporary that will not be committed (not under the registry's lock).
void discard(const std::string& temporary) {
  std::remove(temporary.c_str());
  TemporaryRegistry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  r.temporaries.erase(temporary);
}

}  // namespace

std::string temporary_name_for(const std::string& path) {
  return registered(path + ".tmp-" + std::to_string(::getpid()));
}

std::string temporary_name_keeping_extension(const std::string& path) {
  const std::size_t slash = path.find_last_of('/');
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || (slash != std::string::npos && dot < slash))
    return temporary_name_for(path);
  return registered(path.substr(0, dot) + ".tmp-" + std::to_string(::getpid()) + path.substr(dot));
}

namespace {

// The pid of a temporary's name ("a.bin.tmp-123", "a.tmp-123.png"), or 0 when it is not one;
// `final_name` is set to the name it would have been renamed to.
long temporary_pid(const std::string& name, std::string& final_name) {
  const std::size_t at = name.rfind(".tmp-");
  if (at == std::string::npos || at == 0) return 0;
  std::size_t end = at + 5;
  while (end < name.size() && std::isdigit(static_cast<unsigned char>(name[end]))) ++end;
  if (end == at + 5 || (end < name.size() && name[end] != '.')) return 0;
  final_name = name.substr(0, at) + name.substr(end);
  return std::strtol(name.c_str() + at + 5, nullptr, 10);
}

bool process_is_gone(long pid) {
  return pid > 0 && ::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH;
}

}  // namespace

int remove_stale_temporaries(const std::string& folder, const std::vector<std::string>& only_for) {
  namespace fs = std::filesystem;
  std::set<std::string> finals;
  for (const std::string& f : only_for) finals.insert(fs::path(f).filename().string());
  int removed = 0;
  std::error_code ec;
  for (fs::directory_iterator it(folder.empty() ? "." : folder, ec), end; !ec && it != end;
       it.increment(ec)) {
    const std::string name = it->path().filename().string();
    std::string final_name;
    const long pid = temporary_pid(name, final_name);
    if (!pid || (!finals.empty() && !finals.count(final_name))) continue;
    std::error_code type_ec;
    if (!it->is_regular_file(type_ec) || !process_is_gone(pid)) continue;
    if (fs::remove(it->path(), type_ec)) ++removed;
  }
  return removed;
}

void remove_temporaries_for_exit() {
  TemporaryRegistry& r = registry();
  r.mutex.lock();  // never unlocked: the process exits next
  for (const std::string& p : r.temporaries) ::unlink(p.c_str());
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
  discard(temporary);
  throw InputError(final_path, "",
                   "the PNG was not written whole (" +
                       std::to_string(std::max<std::streamoff>(size, 0)) +
                       " bytes, no end chunk): the disk is full or a file size limit was hit",
                   "free disk space (or raise the limit) and write it again; the previous file "
                   "is left as it was");
}

// The rename itself, under the registry's lock (`r.mutex` held by the caller).
void rename_into_place(TemporaryRegistry& r, const std::string& temporary,
                       const std::string& final_path) {
  r.temporaries.erase(temporary);
  if (std::rename(temporary.c_str(), final_path.c_str()) != 0) {
    const std::string reason = std::strerror(errno);
    std::remove(temporary.c_str());
    throw InputError(final_path, "", "cannot rename the finished output into place: " + reason,
                     "check that the folder is writable");
  }
}

}  // namespace

void commit_temporary(const std::string& temporary, const std::string& final_path,
                      bool deferrable) {
  if (ends_with_png(final_path)) check_png_is_whole(temporary, final_path);
  TemporaryRegistry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  if (r.deferring && deferrable) {
    r.queued.emplace_back(temporary, final_path);
    return;
  }
  rename_into_place(r, temporary, final_path);
}

DeferredCommits::DeferredCommits() {
  TemporaryRegistry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  TL_CHECK(!r.deferring, "one DeferredCommits at a time");
  r.deferring = true;
}

DeferredCommits::~DeferredCommits() {
  TemporaryRegistry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  for (const auto& [temporary, final_path] : r.queued) {
    std::remove(temporary.c_str());
    r.temporaries.erase(temporary);
  }
  r.queued.clear();
  r.deferring = false;
}

void DeferredCommits::commit() {
  throw_if_interrupted();  // an interrupt that came while the last file was written
  TemporaryRegistry& r = registry();
  std::lock_guard<std::mutex> lock(r.mutex);
  std::vector<std::pair<std::string, std::string>> queued = std::move(r.queued);
  r.queued.clear();
  for (std::size_t i = 0; i < queued.size(); ++i) {
    try {
      rename_into_place(r, queued[i].first, queued[i].second);
    } catch (...) {
      for (std::size_t k = i + 1; k < queued.size(); ++k) {
        std::remove(queued[k].first.c_str());
        r.temporaries.erase(queued[k].first);
      }
      throw;
    }
  }
}

void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write,
                           bool deferrable) {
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
      discard(temporary);
      throw;
    }
    if (!out) {
      discard(temporary);
      throw InputError(path, "", "writing failed (disk full or quota exceeded?)",
                       "free some space or choose another output folder");
    }
  }
  commit_temporary(temporary, path, deferrable);
}

}  // namespace tl
