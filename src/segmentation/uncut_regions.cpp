#include "segmentation/uncut_regions.h"

#include <algorithm>
#include <cmath>

#include "field/bin_grid.h"
#include "field/geometry2.h"

namespace tl {
namespace {

bool within(Vec2 p, Vec2 a, Vec2 b, double tol) {
  const Vec2 d = p - closest_point_on_segment(p, a, b);
  return dot(d, d) <= tol * tol;
}

// Whether segments ab and cd come within `tol` of each other. When every endpoint is farther
// than tol from the other segment, the orientation signs below are far from rounding (an
// endpoint near the other's line but beyond its end would bring that end within tol of this
// segment), so a proper crossing is decided correctly.
bool segments_close(Vec2 a, Vec2 b, Vec2 c, Vec2 d, double tol) {
  if (within(c, a, b, tol) || within(d, a, b, tol) || within(a, c, d, tol) || within(b, c, d, tol))
    return true;
  const double o1 = cross(b - a, c - a), o2 = cross(b - a, d - a);
  const double o3 = cross(d - c, a - c), o4 = cross(d - c, b - c);
  return (o1 > 0) != (o2 > 0) && (o3 > 0) != (o4 > 0);
}

uint32_t find_root(std::vector<uint32_t>& parent, uint32_t v) {
  while (parent[v] != v) v = parent[v] = parent[parent[v]];  // path halving
  return v;
}

}  // namespace

UncutRegions uncut_regions(const std::vector<Vec2>& points,
                           const std::vector<std::array<uint32_t, 2>>& edges,
                           const std::vector<char>& member, const std::vector<int>& group,
                           const std::vector<std::array<Vec2, 2>>& segments, double tolerance) {
  const auto n = static_cast<uint32_t>(points.size());
  // Segments in bins of about the mean segment length (a query edge meets a few bins).
  Box2 box;
  double total = 0;
  for (const auto& s : segments) {
    box.add(s[0]), box.add(s[1]);
    total += length(s[1] - s[0]);
  }
  const Vec2 lo = box.lo, hi = box.hi;
  const double extent = box.longer_side();
  const double bin =
      segments.empty()
          ? 1.0
          : std::max({2 * total / static_cast<double>(segments.size()), extent / 4096, 1e-300});
  const BinGrid grid = segments.empty() ? BinGrid() : BinGrid::with_bin_size(lo, hi, bin);
  std::vector<uint32_t> start(grid.size() + 1, 0), items;
  const auto bins_of = [&](Vec2 a, Vec2 b, auto&& visit) {
    grid.for_each_bin({std::min(a.x, b.x) - tolerance, std::min(a.y, b.y) - tolerance},
                      {std::max(a.x, b.x) + tolerance, std::max(a.y, b.y) + tolerance}, visit);
  };
  for (const auto& s : segments) bins_of(s[0], s[1], [&](std::size_t b) { ++start[b + 1]; });
  for (std::size_t i = 1; i < start.size(); ++i) start[i] += start[i - 1];
  items.resize(start.back());
  {
    std::vector<uint32_t> fill(start.begin(), start.end() - 1);
    for (uint32_t i = 0; i < segments.size(); ++i)
      bins_of(segments[i][0], segments[i][1], [&](std::size_t b) { items[fill[b]++] = i; });
  }
  const auto cut = [&](Vec2 a, Vec2 b) {
    if (segments.empty()) return false;
    bool hit = false;
    bins_of(a, b, [&](std::size_t bn) {
      for (uint32_t k = start[bn]; k < start[bn + 1] && !hit; ++k) {
        const auto& s = segments[items[k]];
        hit = segments_close(a, b, s[0], s[1], tolerance);
      }
    });
    return hit;
  };

  // A vertex on (or within tolerance of) a segment is a region of its own: every edge from it
  // comes that close to the segment.
  std::vector<uint32_t> parent(n);
  for (uint32_t v = 0; v < n; ++v) parent[v] = v;
  for (const auto& [a, b] : edges) {
    if (!member[a] || !member[b] || group[a] != group[b]) continue;
    uint32_t ra = find_root(parent, a), rb = find_root(parent, b);
    if (ra == rb || cut(points[a], points[b])) continue;
    if (rb < ra) std::swap(ra, rb);
    parent[rb] = ra;  // the root stays the lowest index: the result does not depend on order
  }
  UncutRegions out;
  out.region.assign(n, UncutRegions::kNotMember);
  for (uint32_t v = 0; v < n; ++v) {
    if (!member[v]) continue;
    out.region[v] = find_root(parent, v);
    if (out.region[v] == v) out.representatives.push_back(v);
  }
  return out;
}

}  // namespace tl
