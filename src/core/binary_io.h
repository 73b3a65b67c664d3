// binary_io.h — plain little-endian serialization for cache files: values that are trivially
// copyable, and vectors of them, with every read bounds-checked (a corrupt file throws
// std::runtime_error, never reads past the end).
#pragma once

#include "core/hash.h"  // fnv1a, used with these readers for checksums

#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace tl {

class BinaryWriter {
 public:
  std::string bytes;

  template <typename T>
  void pod(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    // Copy through a zeroed buffer so that padding bytes are written as zeros: the same
    // values always give the same file.
    unsigned char buf[sizeof(T)];
    std::memset(buf, 0, sizeof(T));
    std::memcpy(buf, &v, sizeof(T));
    bytes.append(reinterpret_cast<const char*>(buf), sizeof(T));
  }
  template <typename T>
  void pods(const std::vector<T>& v) {
    pod<uint64_t>(v.size());
    for (const T& x : v) pod(x);
  }
};

class BinaryReader {
 public:
  BinaryReader(const char* data, std::size_t size) : p_(data), n_(size) {}

  template <typename T>
  T pod() {
    static_assert(std::is_trivially_copyable_v<T>);
    if (sizeof(T) > n_ - at_) throw std::runtime_error("truncated");
    T v;
    std::memcpy(&v, p_ + at_, sizeof(T));
    at_ += sizeof(T);
    return v;
  }
  template <typename T>
  std::vector<T> pods() {
    const uint64_t count = pod<uint64_t>();
    if (count > (n_ - at_) / sizeof(T)) throw std::runtime_error("bad length");
    std::vector<T> v(static_cast<std::size_t>(count));
    for (auto& x : v) x = pod<T>();
    return v;
  }
  // An enumerator stored as its underlying integer; anything above `last` is refused (a value
  // outside the enumeration would index tables out of bounds later).
  template <typename E>
  E enumerator(E last) {
    static_assert(std::is_enum_v<E>);
    using U = std::underlying_type_t<E>;
    const U v = pod<U>();
    if (v < 0 || v > static_cast<U>(last)) throw std::runtime_error("bad enumerator");
    return static_cast<E>(v);
  }
  bool done() const { return at_ == n_; }

 private:
  const char* p_;
  std::size_t n_, at_ = 0;
};

}  // namespace tl
