// stripe_phase_io.h — the stripe phase in the cache, in the checked file format of
// core/checked_file.h (magic "TLPHSv5\n", key, size, payload, checksum), so a second render of
// the same field and period loads it instead of solving again.
//
//   const std::string key = stripe_phase_cache_key(field_key, params);
//   if (auto p = load_stripe_phase(path, key, why)) ... else save_stripe_phase(solve(...), path,
//   key);
#pragma once

#include <optional>
#include <string>

#include "phase/stripe_phase.h"

namespace tl {

// `field_key` identifies the field (the segmentation cache's hash of it serves).
std::string stripe_phase_cache_key(const std::string& field_key, const StripePhaseParams& params);

std::string encode_stripe_phase(const StripePhase& phase);
// Refuses (nothing, `why` set) a payload whose counts disagree or whose enumerators are unknown.
std::optional<StripePhase> decode_stripe_phase(const std::string& payload, std::string& why);

void save_stripe_phase(const StripePhase& phase, const std::string& path, const std::string& key);
std::optional<StripePhase> load_stripe_phase(const std::string& path, const std::string& key,
                                             std::string& why);

}  // namespace tl
