// cache.h — preprocessing runs once: a segmentation is saved under a key made from the field
// and every parameter, and loaded instead of recomputed when nothing changed.
//
// File layout (little endian): "TLSEGv4\n", the 16-hex-digit key, the payload size (u64),
// the payload, and an XXH3 64 checksum of the payload. A file with another key, a wrong
// size or checksum (truncated, tampered) is not used: the caller recomputes and says why.
#pragma once

#include <optional>
#include <string>

#include "segmentation/segmentation.h"

namespace tl {

// The field's share of the cache keys: its points, triangles and tensors hashed, once for all
// the keys made from it (the segmentation's, the cells' and both phases'; hashing a 513² field
// takes about 25 ms).
struct FieldDigest {
  uint64_t hash = 0;
};
FieldDigest digest_field(const TensorField2& field);

// Hash of the field (points, triangles, tensors) and of the parameters' JSON; the two forms give
// the same key.
std::string segmentation_cache_key(const FieldDigest& field, const SegmentationParams& params);
std::string segmentation_cache_key(const TensorField2& field, const SegmentationParams& params);

// The payload save_segmentation checksums and writes (exposed for round-trip tests).
std::string encode_segmentation(const Segmentation& s);

// Atomic write (temporary name, then rename).
void save_segmentation(const Segmentation& s, const std::string& path, const std::string& key);

// The segmentation, or nothing with `why` set ("no cache file", "checksum mismatch", ...).
std::optional<Segmentation> load_segmentation(const std::string& path, const std::string& key,
                                              std::string& why);

// The default cache folder: $TENSORLOOM_CACHE, else $XDG_CACHE_HOME/tensorloom, else
// ~/.cache/tensorloom, else ./.tensorloom-cache.
// The decoding step of load_segmentation, after the checksum (exposed for the fuzzer).
std::optional<Segmentation> decode_segmentation(const std::string& payload, std::string& why);

std::string default_cache_dir();

}  // namespace tl
