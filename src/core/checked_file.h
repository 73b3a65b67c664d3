// checked_file.h — a payload saved with a magic line, a 16-character key, its size and an
// XXH3 64 checksum (core/hash.h), so that a reader can tell "made for other inputs", "truncated"
// and "corrupt" apart from a good file (the cache files of the segmentation and cell stages).
#pragma once

#include <optional>
#include <string>

namespace tl {

// Atomic write (temporary name, then rename). `magic` ends with '\n'; `key` is 16 characters.
void write_checked_file(const std::string& path, const std::string& magic, const std::string& key,
                        const std::string& payload);

// The payload, or nothing with `why` set ("no cache file", "made for other inputs",
// "truncated (size mismatch)", "checksum mismatch (corrupt or tampered)", ...).
std::optional<std::string> read_checked_file(const std::string& path, const std::string& magic,
                                             const std::string& key, std::string& why);

}  // namespace tl
