// atomic_file.h — write a file so that it appears complete or not at all.
//
// Output goes to "<final>.tmp-<pid>" in the same folder (so the rename cannot cross file
// systems), is flushed and closed, and only then renamed over the final name. If anything
// fails, the temporary file is removed and the previous output stays untouched. Every
// temporary name handed out is registered until it is renamed, so that a process ended by a
// signal (core/interrupt.h) removes what it left; and a run that writes several outputs holds
// their renames back (DeferredCommits) until all are written, so that a failure or an
// interrupt in the middle replaces none of the old files.
#pragma once

#include <functional>
#include <ostream>
#include <string>
#include <vector>

namespace tl {

// Calls `write(stream)` on a temporary file next to `path`, then renames it to `path`.
// Throws InputError naming `path` when the folder is not writable, the disk is full, or
// `write` throws (its exception is rethrown after cleanup). An output's rename waits for the
// run's DeferredCommits; a cache file (`deferrable` false) takes its name at once.
void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write,
                           bool deferrable = true);

// The temporary name used for `path` by this process (exposed for tests and for writers,
// such as image libraries, that need a file name rather than a stream).
std::string temporary_name_for(const std::string& path);

// Like temporary_name_for, but keeps the extension last ("a/b.tmp-123.png"), for writers that
// choose the file format by the extension.
std::string temporary_name_keeping_extension(const std::string& path);

// Renames `temporary` to `final_path`, or removes it and throws InputError — also when
// `final_path` is a .png and the file does not end with PNG's end chunk (cut short: a full
// disk, a file size limit; the image library does not say so).
// Under DeferredCommits, checks the file and queues the rename instead (unless `deferrable` is
// false).
void commit_temporary(const std::string& temporary, const std::string& final_path,
                      bool deferrable = true);

// While one is alive (on the main thread, one at a time), commit_temporary checks and queues;
// commit() renames all queued files (after a last interrupt check, core/interrupt.h); the
// destructor removes the temporaries of a run that did not reach commit().
class DeferredCommits {
 public:
  DeferredCommits();
  ~DeferredCommits();
  DeferredCommits(const DeferredCommits&) = delete;
  DeferredCommits& operator=(const DeferredCommits&) = delete;
  void commit();
};

// Removes the temporaries ("<name>.tmp-<pid>", "<stem>.tmp-<pid>.<ext>") in `folder` whose
// process no longer runs (killed with -9, a machine that went down): those of every name, or
// only of the final names in `only_for` when it is not empty. Returns how many it removed.
int remove_stale_temporaries(const std::string& folder,
                             const std::vector<std::string>& only_for = {});

// For the signal thread only: removes every registered temporary and keeps the registry
// locked, so no rename happens after it (the process exits next).
void remove_temporaries_for_exit();

}  // namespace tl
