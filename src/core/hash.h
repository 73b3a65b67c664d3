// hash.h — the two hashes of the project, both pure functions of their input:
//   mix64   SplitMix64's finalizer, a bijective 64-bit mix: per-sample random numbers
//           (render/sampler.h) and per-cell or per-lattice-point values (noise, debug colours);
//   fnv1a   FNV-1a, 64 bits: checksums and cache keys (not cryptographic: it detects
//           accidents, not attacks — a cache file is a local convenience, not a trust boundary).
//
//   uint64_t r = mix64(seed ^ mix64(index));          // well mixed even for counters
//   uint64_t k = fnv1a(bytes.data(), bytes.size());   // chain by passing the last hash as h
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace tl {

constexpr uint64_t mix64(uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

inline uint64_t fnv1a(const void* data, std::size_t n, uint64_t h = 1469598103934665603ull) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < n; ++i) h = (h ^ p[i]) * 1099511628211ull;
  return h;
}

// 16 lower-case hex digits.
inline std::string hex64(uint64_t h) {
  static const char* digits = "0123456789abcdef";
  std::string s(16, '0');
  for (int i = 15; i >= 0; --i, h >>= 4) s[static_cast<std::size_t>(i)] = digits[h & 15];
  return s;
}

}  // namespace tl
