// atomic_file.h — write a file so that it appears complete or not at all.
//
// Output goes to "<final>.tmp-<pid>" in the same folder (so the rename cannot cross file
// systems), is flushed and closed, and only then renamed over the final name. If anything
// fails, the temporary file is removed and the previous output stays untouched.
#pragma once

#include <functional>
#include <ostream>
#include <string>

namespace tl {

// Calls `write(stream)` on a temporary file next to `path`, then renames it to `path`.
// Throws InputError naming `path` when the folder is not writable, the disk is full, or
// `write` throws (its exception is rethrown after cleanup).
void write_file_atomically(const std::string& path,
                           const std::function<void(std::ostream&)>& write);

// The temporary name used for `path` by this process (exposed for tests and for writers,
// such as image libraries, that need a file name rather than a stream).
std::string temporary_name_for(const std::string& path);

// Like temporary_name_for, but keeps the extension last ("a/b.tmp-123.png"), for writers that
// choose the file format by the extension.
std::string temporary_name_keeping_extension(const std::string& path);

// Renames `temporary` to `final_path`, or removes it and throws InputError — also when
// `final_path` is a .png and the file does not end with PNG's end chunk (cut short: a full
// disk, a file size limit; the image library does not say so).
void commit_temporary(const std::string& temporary, const std::string& final_path);

}  // namespace tl
