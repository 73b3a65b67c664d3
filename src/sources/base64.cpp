#include "sources/base64.h"

#include <stdexcept>

namespace tl {
namespace {

int value_of(char c) {
  if (c >= 'A' && c <= 'Z') return c - 'A';
  if (c >= 'a' && c <= 'z') return c - 'a' + 26;
  if (c >= '0' && c <= '9') return c - '0' + 52;
  if (c == '+') return 62;
  if (c == '/') return 63;
  return -1;
}

bool is_space(char c) {
  return c == ' ' || c == '\n' || c == '\r' || c == '\t';
}

}  // namespace

// Decodes one group of four characters (whitespace skipped) into pending_.
bool Base64Stream::next_group() {
  char group[4];
  int got = 0;
  while (got < 4) {
    while (pos_ < text_.size() && is_space(text_[pos_])) ++pos_;
    if (pos_ >= text_.size()) break;
    group[got++] = text_[pos_++];
  }
  if (got == 0) return false;
  if (got < 4) throw std::invalid_argument("base64 text ends inside a 4-character group");
  int v[4];
  int padding = 0;
  for (int i = 0; i < 4; ++i) {
    if (group[i] == '=') {
      if (i < 2) throw std::invalid_argument("misplaced '=' padding in base64 text");
      v[i] = 0;
      ++padding;
    } else {
      if (padding > 0) throw std::invalid_argument("data after '=' padding inside a base64 group");
      v[i] = value_of(group[i]);
      if (v[i] < 0)
        throw std::invalid_argument(std::string("invalid base64 character '") + group[i] + "'");
    }
  }
  const unsigned bits =
      (unsigned(v[0]) << 18) | (unsigned(v[1]) << 12) | (unsigned(v[2]) << 6) | unsigned(v[3]);
  pending_[0] = static_cast<unsigned char>(bits >> 16);
  pending_[1] = static_cast<unsigned char>(bits >> 8);
  pending_[2] = static_cast<unsigned char>(bits);
  pending_count_ = 3 - padding;
  pending_used_ = 0;
  return true;
}

bool Base64Stream::read(std::size_t n, std::vector<unsigned char>& out) {
  while (n > 0) {
    if (pending_used_ == pending_count_ && !next_group()) return false;
    while (n > 0 && pending_used_ < pending_count_) {
      out.push_back(pending_[pending_used_++]);
      --n;
    }
  }
  return true;
}

void Base64Stream::read_all(std::vector<unsigned char>& out) {
  while (true) {
    while (pending_used_ < pending_count_) out.push_back(pending_[pending_used_++]);
    if (!next_group()) return;
  }
}

std::string base64_encode(const unsigned char* data, std::size_t n) {
  static const char* alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((n + 2) / 3 * 4);
  for (std::size_t i = 0; i < n; i += 3) {
    const unsigned b0 = data[i], b1 = i + 1 < n ? data[i + 1] : 0, b2 = i + 2 < n ? data[i + 2] : 0;
    const unsigned bits = (b0 << 16) | (b1 << 8) | b2;
    out += alphabet[(bits >> 18) & 63];
    out += alphabet[(bits >> 12) & 63];
    out += i + 1 < n ? alphabet[(bits >> 6) & 63] : '=';
    out += i + 2 < n ? alphabet[bits & 63] : '=';
  }
  return out;
}

}  // namespace tl
