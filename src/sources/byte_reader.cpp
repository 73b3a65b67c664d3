#include "sources/byte_reader.h"

#include <fstream>

#include "core/error.h"
#include "core/input_file.h"

namespace tl {

std::vector<char> read_file_bytes(const std::string& path, std::size_t max_bytes) {
  require_regular_file(path);  // a FIFO would block the open below
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) throw InputError(path, "", "cannot open the file", "check the path and permissions");
  const std::streamoff size = in.tellg();
  if (size < 0) throw InputError(path, "", "cannot read the file size", "");
  if (static_cast<std::size_t>(size) > max_bytes) {
    throw InputError(path, "",
                     "the file is " + std::to_string(size) + " bytes, above the input limit of " +
                         std::to_string(max_bytes),
                     "raise the limit with --max-input-bytes");
  }
  std::vector<char> bytes(static_cast<std::size_t>(size));
  in.seekg(0);
  if (size > 0 && !in.read(bytes.data(), size))
    throw InputError(path, "", "reading the file failed", "");
  return bytes;
}

void ByteReader::skip_whitespace() {
  while (pos_ < bytes_->size()) {
    const char c = (*bytes_)[pos_];
    if (c == '\n') ++line_;
    if (c != ' ' && c != '\t' && c != '\r' && c != '\n') break;
    ++pos_;
  }
}

std::string_view ByteReader::token() {
  skip_whitespace();
  const std::size_t start = pos_;
  while (pos_ < bytes_->size()) {
    const char c = (*bytes_)[pos_];
    if (c == ' ' || c == '\t' || c == '\r' || c == '\n') break;
    ++pos_;
  }
  return {bytes_->data() + start, pos_ - start};
}

std::string_view ByteReader::expect_token(const char* what) {
  const std::string_view t = token();
  if (t.empty()) fail(std::string("unexpected end of file; expected ") + what);
  return t;
}

std::string_view ByteReader::rest_of_line() {
  const std::size_t start = pos_;
  while (pos_ < bytes_->size() && (*bytes_)[pos_] != '\n') ++pos_;
  std::size_t end = pos_;
  if (end > start && (*bytes_)[end - 1] == '\r') --end;
  if (pos_ < bytes_->size()) ++pos_, ++line_;
  return {bytes_->data() + start, end - start};
}

const char* ByteReader::take(std::size_t n, const std::string& what) {
  if (n > remaining()) {
    fail("truncated file: " + what + " needs " + std::to_string(n) + " bytes, only " +
             std::to_string(remaining()) + " are left",
         "the file is incomplete; write it again");
  }
  const char* p = bytes_->data() + pos_;
  pos_ += n;
  return p;
}

void ByteReader::fail(const std::string& what, const std::string& fix) const {
  const std::string place =
      binary_ ? "byte " + std::to_string(pos_) : "line " + std::to_string(line_);
  throw InputError(file_, place, what, fix);
}

}  // namespace tl
