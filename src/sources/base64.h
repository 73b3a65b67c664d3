// base64.h — the base64 decoding VTK's XML files need.
//
// VTK encodes a data array's header and its data as separate base64 blocks (each padded)
// written back to back, while other writers encode both as one block. Decoding group by group
// (4 characters → 1 to 3 bytes, '=' marking a short group) gives the same byte stream for
// both, so readers never need to know which was used.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace tl {

class Base64Stream {
 public:
  explicit Base64Stream(std::string_view text) : text_(text) {}

  // Appends the next n decoded bytes to `out`; false (out unchanged in size beyond what was
  // decoded) when the text ends early. Throws std::invalid_argument on a non-base64 character
  // (`error_offset()` then says where).
  bool read(std::size_t n, std::vector<unsigned char>& out);
  // Decodes everything that is left.
  void read_all(std::vector<unsigned char>& out);
  std::size_t offset() const { return pos_; }

 private:
  std::string_view text_;
  std::size_t pos_ = 0;
  unsigned char pending_[3] = {0, 0, 0};
  int pending_count_ = 0, pending_used_ = 0;
  bool next_group();
};

std::string base64_encode(const unsigned char* data, std::size_t n);

}  // namespace tl
