// map_faces.h — internal to src/segmentation/: what segment_field and the refiner both need
// to know of the planar map's faces (their boundary points, an even-odd region with distances
// to its sides, the kind of a chain's side).
#pragma once

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

#include "field/geometry2.h"
#include "segmentation/planar_map.h"
#include "segmentation/segmentation.h"

namespace tl {

using Clock = std::chrono::steady_clock;
inline double since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

inline std::vector<Vec2> loop_points(const MapSnapshot& snap, const std::vector<ChainUse>& loop) {
  std::vector<Vec2> poly;
  for (const ChainUse& u : loop) {
    const auto& pts = snap.chains[u.chain].points;
    if (u.reversed)
      poly.insert(poly.end(), pts.rbegin(), pts.rend() - 1);
    else
      poly.insert(poly.end(), pts.begin(), pts.end() - 1);
  }
  return poly;
}

// Even-odd point-in-polygon over the outer loop and the holes of a face.
struct FaceRegion {
  std::vector<std::vector<Vec2>> loops;
  std::vector<std::vector<SideKind>> kinds;  // kinds[l][i]: the edge from loops[l][i] to the next
  double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;

  bool contains(Vec2 p) const {
    if (p.x < xmin || p.x > xmax || p.y < ymin || p.y > ymax) return false;
    return point_in_loops(loops, p);
  }

  // Distance from p to the nearest boundary edge (of the given kind, or any), and its kind.
  double nearest(Vec2 p, const SideKind* only, SideKind* kind) const {
    double best = 1e300;
    for (std::size_t l = 0; l < loops.size(); ++l) {
      const auto& poly = loops[l];
      for (std::size_t i = 0; i < poly.size(); ++i) {
        if (only && kinds[l][i] != *only) continue;
        const double d = distance_to_segment(p, poly[i], poly[(i + 1) % poly.size()]);
        if (d < best) {
          best = d;
          if (kind) *kind = kinds[l][i];
        }
      }
    }
    return best;
  }
  SideKind nearest_kind(Vec2 p) const {
    SideKind k = SideKind::kBoundary;
    nearest(p, nullptr, &k);
    return k;
  }
  double distance_to_boundary(Vec2 p) const { return nearest(p, nullptr, nullptr); }
  double distance_to_kind(Vec2 p, SideKind k) const { return nearest(p, &k, nullptr); }
  // distance_to_kind(p, k) < r, found without measuring every side: it stops at the first side
  // closer than r and skips sides whose bounding box is farther (by a margin far above the
  // distance's rounding, so that the answer is distance_to_kind's). The refiner asks it for
  // every seed candidate and every point of a traced split line.
  bool kind_within(Vec2 p, SideKind k, double r) const {
    const double slack = 1e-9 * (r + std::abs(p.x) + std::abs(p.y));
    for (std::size_t l = 0; l < loops.size(); ++l) {
      const auto& poly = loops[l];
      for (std::size_t i = 0; i < poly.size(); ++i) {
        if (kinds[l][i] != k) continue;
        const Vec2 a = poly[i], b = poly[(i + 1) % poly.size()];
        const double dx = std::max({0.0, std::min(a.x, b.x) - p.x, p.x - std::max(a.x, b.x)});
        const double dy = std::max({0.0, std::min(a.y, b.y) - p.y, p.y - std::max(a.y, b.y)});
        if (dx > r + slack || dy > r + slack) continue;  // the side is farther than r
        if (distance_to_segment(p, a, b) < r) return true;
      }
    }
    return false;
  }
};

inline SideKind side_kind(const std::vector<SegLine>& lines, const Chain& chain) {
  const SegLine& l = lines[chain.line];
  if (l.origin == LineOrigin::kBoundary) return SideKind::kBoundary;
  return l.field == EigenField::kMajor ? SideKind::kMajor : SideKind::kMinor;
}

inline FaceRegion region_of(const MapSnapshot& snap, const std::vector<SegLine>& lines,
                            const MapFace& f) {
  FaceRegion r;
  const auto add = [&](const std::vector<ChainUse>& loop) {
    r.loops.push_back(loop_points(snap, loop));
    std::vector<SideKind> k;
    for (const ChainUse& u : loop)
      k.insert(k.end(), snap.chains[u.chain].points.size() - 1,
               side_kind(lines, snap.chains[u.chain]));
    r.kinds.push_back(std::move(k));
  };
  add(f.outer);
  for (const auto& h : f.holes) add(h);
  for (const auto& l : r.loops)
    for (const Vec2& p : l)
      r.xmin = std::min(r.xmin, p.x), r.xmax = std::max(r.xmax, p.x),
      r.ymin = std::min(r.ymin, p.y), r.ymax = std::max(r.ymax, p.y);
  return r;
}

}  // namespace tl
