#include "phase/stripe_phase_io.h"

#include <algorithm>
#include <cstdio>

#include "core/binary_io.h"
#include "core/checked_file.h"
#include "phase/subdivided_mesh.h"

namespace tl {
namespace {

constexpr char kMagic[] = "TLPHSv5\n";  // v5: XXH3 checksums

}  // namespace

std::string stripe_phase_cache_key(const std::string& field_key, const StripePhaseParams& p) {
  uint64_t h = fnv1a(kMagic, sizeof(kMagic));
  h = fnv1a(field_key.data(), field_key.size(), h);
  const int field = static_cast<int>(p.field);
  h = fnv1a(&field, sizeof field, h);
  h = fnv1a(&p.period, sizeof p.period, h);
  h = fnv1a(&p.iterations, sizeof p.iterations, h);
  h = fnv1a(&p.relaxation, sizeof p.relaxation, h);
  const uint64_t direct_below = p.direct_below;
  h = fnv1a(&direct_below, sizeof direct_below, h);
  h = fnv1a(&p.sweeps, sizeof p.sweeps, h);
  h = fnv1a(&p.subdivision, sizeof p.subdivision, h);
  h = xxh3(p.frequency_scale.data(), p.frequency_scale.size() * sizeof(double), h);
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

std::string encode_stripe_phase(const StripePhase& s) {
  BinaryWriter w;
  w.pod(s.field), w.pod(s.frequency), w.pod(s.eigenvalue), w.pod(uint8_t{s.frequency_scaled});
  w.pod(s.subdivision);
  w.pods(s.corner_phase), w.pods(s.kind);
  w.pod(static_cast<uint64_t>(s.branches.size()));
  for (const BranchPhases& b : s.branches) w.pod(b.triangle), w.pod(b.phase);
  return w.bytes;
}

std::optional<StripePhase> decode_stripe_phase(const std::string& payload, std::string& why) {
  try {
    BinaryReader r(payload.data(), payload.size());
    StripePhase s;
    s.field = r.enumerator(EigenField::kMinor);
    s.frequency = r.pod<double>(), s.eigenvalue = r.pod<double>();
    const auto scaled = r.pod<uint8_t>();
    if (scaled > 1) throw std::runtime_error("bad flag");
    s.frequency_scaled = scaled == 1;
    s.subdivision = r.pod<int>();
    if (s.subdivision < 1 || s.subdivision > kMaxSubdivision)
      throw std::runtime_error("bad subdivision");
    s.corner_phase = r.pods<std::array<double, 3>>();
    const auto kinds = r.pods<uint8_t>();
    if (kinds.size() != s.corner_phase.size())
      throw std::runtime_error("phase and triangle kinds disagree in count");
    for (uint8_t k : kinds) {
      if (k > static_cast<uint8_t>(PhaseTriangle::kForkNegative))
        throw std::runtime_error("bad enumerator");
      s.kind.push_back(static_cast<PhaseTriangle>(k));
    }
    // One entry per branch triangle, in increasing order (sample_phase searches them).
    const auto branches = r.pod<uint64_t>();
    if (branches > s.kind.size()) throw std::runtime_error("more branch entries than triangles");
    for (uint64_t k = 0; k < branches; ++k) {
      BranchPhases b;
      b.triangle = r.pod<uint32_t>();
      b.phase = r.pod<std::array<std::array<double, 3>, 3>>();
      if (b.triangle >= s.kind.size() || s.kind[b.triangle] != PhaseTriangle::kBranch ||
          (!s.branches.empty() && b.triangle <= s.branches.back().triangle))
        throw std::runtime_error("branch entry for a triangle that is not a branch triangle");
      s.branches.push_back(b);
    }
    if (static_cast<std::size_t>(
            std::count(s.kind.begin(), s.kind.end(), PhaseTriangle::kBranch)) != s.branches.size())
      throw std::runtime_error("a branch triangle without its phases");
    if (!r.done()) throw std::runtime_error("trailing bytes");
    return s;
  } catch (const std::exception& e) {
    why = std::string("unreadable: ") + e.what();
    return std::nullopt;
  }
}

void save_stripe_phase(const StripePhase& phase, const std::string& path, const std::string& key) {
  write_checked_file(path, kMagic, key, encode_stripe_phase(phase));
}

std::optional<StripePhase> load_stripe_phase(const std::string& path, const std::string& key,
                                             std::string& why) {
  const std::optional<std::string> payload = read_checked_file(path, kMagic, key, why);
  if (!payload) return std::nullopt;
  return decode_stripe_phase(*payload, why);
}

}  // namespace tl
