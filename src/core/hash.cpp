#include "core/hash.h"

// xxHash's implementation compiled here, from its header (no library to load at start-up).
#define XXH_INLINE_ALL
#include <xxhash.h>

namespace tl {

uint64_t xxh3(const void* data, std::size_t n, uint64_t seed) {
  return XXH3_64bits_withSeed(data, n, seed);
}

}  // namespace tl
