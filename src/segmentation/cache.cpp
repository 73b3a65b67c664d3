#include "segmentation/cache.h"

#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <type_traits>

#include "core/atomic_file.h"
#include "core/binary_io.h"
#include "core/checked_file.h"
#include "segmentation/params_json.h"

namespace tl {
namespace {

constexpr char kMagic[] = "TLSEGv4\n";  // v4: XXH3 checksums and digest
// What the same field and parameters segment into: raised with every change of the algorithm
// that changes a result, so that no cache made by an earlier version is read as this one's
// (2: issue 33's mirror-symmetric topology — the shortest of duplicate separatrices, mean
// linearizations, lone centres, spokes kept from merges).
constexpr uint32_t kSegmentationResults = 2;

Segmentation segmentation_of(BinaryReader& r) {
  Segmentation s;
  s.scale.lambda_ref = r.pod<double>(), s.scale.relative_shear_constant = r.pod<double>();
  s.scale.lambda_ref_auto = r.pod<uint8_t>() != 0,
  s.scale.relative_shear_auto = r.pod<uint8_t>() != 0;
  const uint64_t points = r.pod<uint64_t>();
  for (uint64_t i = 0; i < points; ++i) {
    DegeneratePoint p;
    p.position = r.pod<Vec2>(), p.triangle = r.pod<uint32_t>(),
    p.type = r.enumerator(DegenerateType::kHigherOrder);
    p.delta = r.pod<double>(), p.a = r.pod<double>(), p.b = r.pod<double>(), p.c = r.pod<double>(),
    p.d = r.pod<double>();
    p.rays = r.pods<DegenerateRay>();
    p.index2 = r.pod<int>(), p.radius = r.pod<double>(), p.members = r.pods<Vec2>();
    s.degenerate.points.push_back(std::move(p));
  }
  s.degenerate.elements = r.pods<DegenerateElement>();
  s.tensorline = r.pod<TensorlineParams>();
  s.duplicate_separatrices = r.pod<int>(), s.joined_separatrices = r.pod<int>();
  const uint64_t lines = r.pod<uint64_t>();
  for (uint64_t i = 0; i < lines; ++i) {
    SegLine l;
    l.points = r.pods<Vec2>(), l.origin = r.enumerator(LineOrigin::kRefinement),
    l.field = r.enumerator(EigenField::kMinor), l.stop = r.enumerator(StopReason::kStepCollapse);
    l.from = r.pod<int>(), l.ray = r.pod<int>();
    s.lines.push_back(std::move(l));
  }
  const uint64_t chains = r.pod<uint64_t>();
  for (uint64_t i = 0; i < chains; ++i) {
    Chain c;
    c.points = r.pods<Vec2>(), c.line = r.pod<int>(), c.lines = r.pods<int>();
    s.chains.push_back(std::move(c));
  }
  const uint64_t cells = r.pod<uint64_t>();
  for (uint64_t i = 0; i < cells; ++i) {
    Cell c;
    c.id = r.pod<uint32_t>(), c.cls = r.enumerator(CellClass::kOther), c.outer = r.pods<ChainUse>();
    const uint64_t holes = r.pod<uint64_t>();
    for (uint64_t h = 0; h < holes; ++h) c.holes.push_back(r.pods<ChainUse>());
    const uint64_t sides = r.pod<uint64_t>();
    for (uint64_t k = 0; k < sides; ++k) {
      CellSide side;
      side.kind = r.enumerator(SideKind::kMinor), side.points = r.pods<Vec2>();
      c.sides.push_back(std::move(side));
    }
    c.area = r.pod<double>(), c.hanging_nodes = r.pods<Vec2>(), c.degenerate_points = r.pods<int>();
    c.scalar_min = r.pods<double>(), c.scalar_max = r.pods<double>();
    c.split_refused = r.pod<uint8_t>() != 0;
    s.cells.push_back(std::move(c));
  }
  s.stats = r.pod<SegmentationStats>();
  // Indices must be in range, whatever the file says.
  for (const Chain& c : s.chains)
    if (c.line < 0 || static_cast<std::size_t>(c.line) >= s.lines.size())
      throw std::runtime_error("bad line index");
  for (const Cell& c : s.cells) {
    for (const ChainUse& u : c.outer)
      if (u.chain >= s.chains.size()) throw std::runtime_error("bad chain index");
    for (const auto& h : c.holes)
      for (const ChainUse& u : h)
        if (u.chain >= s.chains.size()) throw std::runtime_error("bad chain index");
  }
  if (!r.done()) throw std::runtime_error("trailing bytes");
  return s;
}

}  // namespace

std::string encode_segmentation(const Segmentation& s) {
  BinaryWriter w;
  w.pod(s.scale.lambda_ref), w.pod(s.scale.relative_shear_constant);
  w.pod<uint8_t>(s.scale.lambda_ref_auto), w.pod<uint8_t>(s.scale.relative_shear_auto);
  w.pod<uint64_t>(s.degenerate.points.size());
  for (const DegeneratePoint& p : s.degenerate.points) {
    w.pod(p.position), w.pod(p.triangle), w.pod(p.type), w.pod(p.delta), w.pod(p.a), w.pod(p.b),
        w.pod(p.c), w.pod(p.d);
    w.pods(p.rays);
    w.pod(p.index2), w.pod(p.radius), w.pods(p.members);
  }
  w.pods(s.degenerate.elements);
  w.pod(s.tensorline);
  w.pod(s.duplicate_separatrices), w.pod(s.joined_separatrices);
  w.pod<uint64_t>(s.lines.size());
  for (const SegLine& l : s.lines)
    w.pods(l.points), w.pod(l.origin), w.pod(l.field), w.pod(l.stop), w.pod(l.from), w.pod(l.ray);
  w.pod<uint64_t>(s.chains.size());
  for (const Chain& c : s.chains) w.pods(c.points), w.pod(c.line), w.pods(c.lines);
  w.pod<uint64_t>(s.cells.size());
  for (const Cell& c : s.cells) {
    w.pod(c.id), w.pod(c.cls), w.pods(c.outer);
    w.pod<uint64_t>(c.holes.size());
    for (const auto& h : c.holes) w.pods(h);
    w.pod<uint64_t>(c.sides.size());
    for (const CellSide& side : c.sides) w.pod(side.kind), w.pods(side.points);
    w.pod(c.area), w.pods(c.hanging_nodes), w.pods(c.degenerate_points), w.pods(c.scalar_min),
        w.pods(c.scalar_max), w.pod<uint8_t>(c.split_refused);
  }
  w.pod(s.stats);
  return w.bytes;
}

FieldDigest digest_field(const TensorField2& field) {
  uint64_t h = xxh3(kMagic, sizeof(kMagic));
  h = xxh3(field.mesh.points.data(), field.mesh.points.size() * sizeof(Vec2), h);
  h = xxh3(field.mesh.triangles.data(),
           field.mesh.triangles.size() * sizeof(field.mesh.triangles[0]), h);
  h = xxh3(field.tensors.data(), field.tensors.size() * sizeof(SymTensor2), h);
  return {h};
}

std::string segmentation_cache_key(const TensorField2& field, const SegmentationParams& params) {
  return segmentation_cache_key(digest_field(field), params);
}

std::string segmentation_cache_key(const FieldDigest& field, const SegmentationParams& params) {
  uint64_t h = field.hash;  // the FNV chain goes on from the field's bytes to the parameters'
  h = fnv1a(&kSegmentationResults, sizeof kSegmentationResults, h);
  nlohmann::json j = to_json(params);
  // The scale as given; an automatic one is a function of the field, hashed above.
  const auto given = [](const std::optional<double>& v) {
    return v ? nlohmann::json(*v) : nlohmann::json("auto");
  };
  j["field_scale"] = {{"lambda_ref", given(params.scale.lambda_ref)},
                      {"relative_shear_constant", given(params.scale.relative_shear_constant)}};
  const std::string p = j.dump();
  h = fnv1a(p.data(), p.size(), h);
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h));
  return hex;
}

void save_segmentation(const Segmentation& s, const std::string& path, const std::string& key) {
  write_checked_file(path, kMagic, key, encode_segmentation(s));
}

std::optional<Segmentation> load_segmentation(const std::string& path, const std::string& key,
                                              std::string& why) {
  const std::optional<std::string> payload = read_checked_file(path, kMagic, key, why);
  if (!payload) return std::nullopt;
  return decode_segmentation(*payload, why);
}

// Every index in a decoded segmentation refers to something that exists (a tampered file
// with a valid checksum must not send later stages out of bounds).
static void check_references(const Segmentation& s) {
  const auto in = [](long long i, std::size_t n, bool none_allowed) {
    return (none_allowed && i == -1) || (i >= 0 && static_cast<std::size_t>(i) < n);
  };
  const std::size_t points = s.degenerate.points.size();
  for (const SegLine& l : s.lines)
    if (!in(l.from, points, true)) throw std::runtime_error("bad degenerate point index");
  for (const Chain& c : s.chains) {
    if (!in(c.line, s.lines.size(), true)) throw std::runtime_error("bad line index");
    for (int l : c.lines)
      if (!in(l, s.lines.size(), false)) throw std::runtime_error("bad line index");
  }
  for (const Cell& c : s.cells) {
    for (const ChainUse& u : c.outer)
      if (u.chain >= s.chains.size()) throw std::runtime_error("bad chain index");
    for (const auto& hole : c.holes)
      for (const ChainUse& u : hole)
        if (u.chain >= s.chains.size()) throw std::runtime_error("bad chain index");
    for (int d : c.degenerate_points)
      if (!in(d, points, false)) throw std::runtime_error("bad degenerate point index");
  }
}

std::optional<Segmentation> decode_segmentation(const std::string& payload, std::string& why) {
  try {
    BinaryReader r(payload.data(), payload.size());
    Segmentation s = segmentation_of(r);
    check_references(s);
    return s;
  } catch (const std::exception& e) {
    why = std::string("unreadable: ") + e.what();
    return std::nullopt;
  }
}

std::string default_cache_dir() {
  if (const char* d = std::getenv("TENSORLOOM_CACHE"); d && *d) return d;
  if (const char* d = std::getenv("XDG_CACHE_HOME"); d && *d) return std::string(d) + "/tensorloom";
  if (const char* d = std::getenv("HOME"); d && *d) return std::string(d) + "/.cache/tensorloom";
  return ".tensorloom-cache";
}

}  // namespace tl
