// input_file.h — what a path is, judged before it is opened: a FIFO blocks open() until a
// writer comes, a folder opens as a stream of nothing (its "size" is not a file's), a device
// never ends. tensorloom reads regular files only (symbolic links followed), and judges a file
// by its first bytes before it reads it whole.
//
//   require_regular_file("stress.vtu");   // InputError naming the path and what it is instead
//   std::vector<char> head = read_file_head("stress.vtu", 4096);
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace tl {

// "" for a regular file; otherwise what the path is ("does not exist", "is a folder", "is a
// FIFO (named pipe)", "is a device", "is a socket"). Never opens the path.
std::string not_a_regular_file(const std::string& path);

// Throws InputError naming `path` (and what it is instead) unless it is a regular file.
void require_regular_file(const std::string& path);

// The first `n` bytes (fewer for a shorter file) of a regular file; InputError as above.
std::vector<char> read_file_head(const std::string& path, std::size_t n);

}  // namespace tl
