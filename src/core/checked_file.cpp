#include "core/checked_file.h"

#include <cstring>
#include <fstream>

#include "core/atomic_file.h"
#include "core/binary_io.h"
#include "core/input_file.h"

namespace tl {

void write_checked_file(const std::string& path, const std::string& magic, const std::string& key,
                        const std::string& payload) {
  const uint64_t size = payload.size(), sum = xxh3(payload.data(), payload.size());
  write_file_atomically(
      path,
      [&](std::ostream& out) {
        out.write(magic.data(), static_cast<std::streamsize>(magic.size()));
        out.write(key.data(), static_cast<std::streamsize>(key.size()));
        out.write(reinterpret_cast<const char*>(&size), 8);
        out.write(payload.data(), static_cast<std::streamsize>(payload.size()));
        out.write(reinterpret_cast<const char*>(&sum), 8);
      },
      /*deferrable=*/false);  // a cache file is not one of a run's outputs
}

std::optional<std::string> read_checked_file(const std::string& path, const std::string& magic,
                                             const std::string& key, std::string& why) {
  const std::string what = not_a_regular_file(path);
  if (what == "does not exist") {
    why = "no cache file";
    return std::nullopt;
  }
  if (!what.empty()) {  // a FIFO would block the open; a folder has no size
    why = what + ", not a cache file (remove it)";
    return std::nullopt;
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    why = "no cache file";
    return std::nullopt;
  }
  // One read into a string of the file's size (a stringstream grew and copied it several
  // times: 2 % of a Fig. 4c render's process, whose cache files are 60 MB).
  in.seekg(0, std::ios::end);
  const std::streamoff length = in.tellg();
  in.seekg(0, std::ios::beg);
  if (length < 0) {
    why = "cannot read the cache file";
    return std::nullopt;
  }
  std::string bytes(static_cast<std::size_t>(length), '\0');
  if (!in.read(bytes.data(), length)) {
    why = "cannot read the cache file";
    return std::nullopt;
  }
  const std::size_t head = magic.size() + key.size() + 8;
  if (bytes.size() < head + 8 || bytes.compare(0, magic.size(), magic) != 0) {
    why = "not a tensorloom cache file, or truncated";
    return std::nullopt;
  }
  if (bytes.compare(magic.size(), key.size(), key) != 0) {
    why = "made for other inputs";
    return std::nullopt;
  }
  uint64_t size = 0, sum = 0;
  std::memcpy(&size, bytes.data() + head - 8, 8);
  if (size != bytes.size() - head - 8) {
    why = size > bytes.size() - head - 8 ? "truncated (shorter than its header says)"
                                         : "longer than its header says (bytes appended)";
    return std::nullopt;
  }
  std::memcpy(&sum, bytes.data() + head + size, 8);
  if (sum != xxh3(bytes.data() + head, size)) {
    why = "checksum mismatch (corrupt or tampered)";
    return std::nullopt;
  }
  bytes.resize(head + size);  // the payload in place: no second copy
  bytes.erase(0, head);
  return bytes;
}

}  // namespace tl
