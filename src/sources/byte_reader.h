// byte_reader.h — a cursor over a file's bytes for the VTK parsers, with line numbers, so
// every error can say where it happened.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace tl {

// Reads a whole file; throws InputError when it cannot be opened or is larger than
// `max_bytes` (default 8 GiB: a bound on memory, raised with --max-input-bytes).
std::vector<char> read_file_bytes(const std::string& path,
                                  std::size_t max_bytes = std::size_t{8} << 30);

class ByteReader {
 public:
  ByteReader(const std::vector<char>& bytes, std::string file)
      : bytes_(&bytes), file_(std::move(file)) {}

  bool at_end() const { return pos_ >= bytes_->size(); }
  std::size_t pos() const { return pos_; }
  std::size_t remaining() const { return bytes_->size() - pos_; }
  int line() const { return line_; }
  const std::string& file() const { return file_; }

  // Skips spaces, tabs, carriage returns and newlines.
  void skip_whitespace();
  // The next whitespace-delimited token ("" at the end of the file).
  std::string_view token();
  // The next token, which must exist; `what` names it in the error.
  std::string_view expect_token(const char* what);
  // The rest of the current line (without its newline), consuming the newline.
  std::string_view rest_of_line();
  // Raw bytes; throws a "truncated" error naming `what` when fewer are left.
  const char* take(std::size_t n, const std::string& what);

  // In binary files line numbers mean little: errors then name the byte offset instead.
  void set_binary(bool binary) { binary_ = binary; }

  [[noreturn]] void fail(const std::string& what, const std::string& fix = "") const;

 private:
  const std::vector<char>* bytes_;  // a pointer, so that a reader can be copied to peek ahead
  std::string file_;
  std::size_t pos_ = 0;
  int line_ = 1;
  bool binary_ = false;
};

}  // namespace tl
