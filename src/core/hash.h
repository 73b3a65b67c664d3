// hash.h — the two hashes of the project, both pure functions of their input:
//   mix64   SplitMix64's finalizer, a bijective 64-bit mix: per-sample random numbers
//           (render/sampler.h) and per-cell or per-lattice-point values (noise, debug colours);
//   fnv1a   FNV-1a, 64 bits: cache keys of small inputs (parameters), the scene's hash and the
//           input files' in an EXR's provenance (those stay as older EXRs recorded them);
//   xxh3    xxHash's XXH3, 64 bits: checksums of cache files and the field's digest, tens of
//           megabytes at 513² (FNV-1a takes a byte a step: 1.2 ns a byte here, 46 ms of a
//           default render's start; XXH3 about 0.05). Neither is cryptographic: they detect
//           accidents, not attacks — a cache file is a local convenience, not a trust boundary.
//
//   uint64_t r = mix64(seed ^ mix64(index));          // well mixed even for counters
//   uint64_t k = fnv1a(bytes.data(), bytes.size());   // chain by passing the last hash as h
//   uint64_t c = xxh3(bytes.data(), bytes.size());    // chain by passing the last hash as seed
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

// XXH3_64bits_withSeed: the same value on every machine and instruction set (xxHash's spec).
uint64_t xxh3(const void* data, std::size_t n, uint64_t seed = 0);

// 16 lower-case hex digits.
inline std::string hex64(uint64_t h) {
  static const char* digits = "0123456789abcdef";
  std::string s(16, '0');
  for (int i = 15; i >= 0; --i, h >>= 4) s[static_cast<std::size_t>(i)] = digits[h & 15];
  return s;
}

}  // namespace tl
