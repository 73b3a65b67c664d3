#include "shading/line_art.h"

#include <algorithm>
#include <cmath>

namespace tl {
namespace {

// Distance from a point to a dashed run's "on" pieces, given the perpendicular distance
// `across` and the arc position `along` of its closest point on the run.
double dashed_distance(double across, double along, double dash) {
  const double phase = std::fmod(along, 2 * dash);
  if (phase <= dash) return across;
  return std::hypot(across, std::min(phase - dash, 2 * dash - phase));
}

double cross2(Vec2 a, Vec2 b) {
  return a.x * b.y - a.y * b.x;
}

// The distance to the triangle's nearest side, positive inside (either orientation) and
// negative outside: a filled shape covers 0.5 + this / pixel of a pixel.
double signed_distance_to_triangle(Vec2 p, const ArtTriangle& t) {
  const double d1 = cross2(t.b - t.a, p - t.a), d2 = cross2(t.c - t.b, p - t.b),
               d3 = cross2(t.a - t.c, p - t.c);
  const bool negative = d1 < 0 || d2 < 0 || d3<0, positive = d1> 0 || d2 > 0 || d3 > 0;
  const double d = std::min({distance_to_segment(p, t.a, t.b), distance_to_segment(p, t.b, t.c),
                             distance_to_segment(p, t.c, t.a)});
  return negative && positive ? -d : d;
}

}  // namespace

void index_line_art(LineArt& art, const Box2& domain) {
  art.segments.clear();
  for (uint32_t r = 0; r < art.runs.size(); ++r) {
    double start = 0;
    const std::vector<Vec2>& pts = art.runs[r].points;
    for (std::size_t k = 0; k + 1 < pts.size(); ++k) {
      art.segments.push_back({pts[k], pts[k + 1], r, start});
      start += length(pts[k + 1] - pts[k]);
    }
    art.widest_px = std::max(art.widest_px, art.runs[r].width_px);
  }
  art.grid =
      BinGrid::with_bin_size(domain.lo, domain.hi, std::max(domain.longer_side(), 1e-12) / 256);
  art.segment_bins.assign(art.grid.size(), {});
  art.triangle_bins.assign(art.grid.size(), {});
  for (uint32_t i = 0; i < art.segments.size(); ++i) {
    const auto& s = art.segments[i];
    art.grid.for_each_bin({std::min(s.a.x, s.b.x), std::min(s.a.y, s.b.y)},
                          {std::max(s.a.x, s.b.x), std::max(s.a.y, s.b.y)},
                          [&](std::size_t bin) { art.segment_bins[bin].push_back(i); });
  }
  for (uint32_t i = 0; i < art.triangles.size(); ++i) {
    const ArtTriangle& t = art.triangles[i];
    art.grid.for_each_bin({std::min({t.a.x, t.b.x, t.c.x}), std::min({t.a.y, t.b.y, t.c.y})},
                          {std::max({t.a.x, t.b.x, t.c.x}), std::max({t.a.y, t.b.y, t.c.y})},
                          [&](std::size_t bin) { art.triangle_bins[bin].push_back(i); });
  }
}

namespace {

// The mark that covers most of a pixel at `position`: its coverage, colour and index (runs
// first, then triangles after them); cover 0 where none does.
struct BestMark {
  double cover = 0;
  double distance =
      INFINITY;  // from the mark's centre line (a run) or sides (a triangle: < 0 inside)
  const Rgb* color = nullptr;
  uint32_t index = UINT32_MAX;
};

BestMark best_mark(const LineArt& art, Vec2 position, double pixel) {
  BestMark best;
  if (!(pixel > 0) || art.grid.size() == 0) return best;
  const double reach = (0.5 * art.widest_px + 1) * pixel;
  // The strongest cover wins; among marks that cover alike (the pixel inside several), the
  // nearest, then the lower index: order-free, and a line's colour is its nearest segment's.
  const auto take = [&](double cover, double distance, uint32_t index, const Rgb& c) {
    if (cover == 0) return;
    if (cover > best.cover ||
        (cover == best.cover &&
         (distance < best.distance || (distance == best.distance && index < best.index))))
      best = {cover, distance, &c, index};
  };
  const Vec2 lo{position.x - reach, position.y - reach}, hi{position.x + reach, position.y + reach};
  art.grid.for_each_bin(lo, hi, [&](std::size_t bin) {
    for (uint32_t i : art.segment_bins[bin]) {
      const auto& s = art.segments[i];
      const ArtRun& run = art.runs[s.run];
      const Vec2 c = closest_point_on_segment(position, s.a, s.b);
      double d = length(position - c);
      if (run.dashed) d = dashed_distance(d, s.start + length(c - s.a), art.dash_px * pixel);
      take(std::clamp(0.5 + (0.5 * run.width_px * pixel - d) / pixel, 0.0, 1.0), d, s.run,
           run.color);
    }
    for (uint32_t i : art.triangle_bins[bin]) {
      const ArtTriangle& t = art.triangles[i];
      const double sd = signed_distance_to_triangle(position, t);
      take(std::clamp(0.5 + sd / pixel, 0.0, 1.0), -sd, static_cast<uint32_t>(art.runs.size()) + i,
           t.color);
    }
  });
  return best;
}

}  // namespace

Rgba shade_line_art(const LineArt& art, Vec2 position, double pixel_world) {
  const BestMark m = best_mark(art, position, pixel_world);
  return m.color ? opaque(*m.color, m.cover) : Rgba{};
}

uint32_t line_art_line_at(const LineArt& art, Vec2 position, double pixel_world) {
  const BestMark m = best_mark(art, position, pixel_world);
  if (m.cover < 0.5) return kNoLine;
  return m.index < art.runs.size() ? art.runs[m.index].line
                                   : art.triangles[m.index - art.runs.size()].line;
}

}  // namespace tl
