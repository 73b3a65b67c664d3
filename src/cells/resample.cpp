#include "cells/resample.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tl {
namespace {

// Angle in [0, π/2] between two lines (directions without sign).
double line_angle(Vec2 a, Vec2 b) {
  const double la = length(a), lb = length(b);
  if (la == 0 || lb == 0) return 0;
  return std::acos(std::clamp(std::abs(dot(a, b)) / (la * lb), 0.0, 1.0));
}

}  // namespace

ResampleResult resample_polyline(const std::vector<Vec2>& line, double d_min, double d_max,
                                 double max_angle_degrees,
                                 const std::function<bool(Vec2, Vec2&)>& direction_at) {
  ResampleResult out;
  if (line.size() < 2) {
    out.points = line;
    return out;
  }
  std::vector<double> arc(line.size(), 0.0);
  for (std::size_t i = 1; i < line.size(); ++i) arc[i] = arc[i - 1] + length(line[i] - line[i - 1]);
  const double total = arc.back();
  const double target = 0.5 * (d_min + d_max);
  const int pieces = std::max(1, static_cast<int>(std::lround(total / target)));

  // Original vertex index of each new point (−1: a point between original vertices).
  struct Sample {
    Vec2 p;
    double s;
  };
  std::vector<Sample> samples;
  std::size_t seg = 0;
  for (int k = 0; k <= pieces; ++k) {
    if (k == 0) {
      samples.push_back({line.front(), 0});
      continue;
    }
    if (k == pieces) {
      samples.push_back({line.back(), total});
      continue;
    }
    const double s = total * k / pieces;
    while (seg + 2 < line.size() && arc[seg + 1] < s) ++seg;
    const double len = arc[seg + 1] - arc[seg];
    const double f = len > 0 ? (s - arc[seg]) / len : 0;
    samples.push_back({line[seg] + f * (line[seg + 1] - line[seg]), s});
  }

  // Angle criterion, between consecutive samples a and b: the worst original vertex in
  // between goes back in, and both halves are checked again.
  const double max_angle = max_angle_degrees * std::numbers::pi / 180;
  // The chord's deviation from what it replaces, and the original vertex strictly between
  // the two samples that lies farthest from the chord (0: none).
  const auto deviation = [&](Vec2 a, Vec2 b, double sa, double sb, std::size_t& worst) {
    const Vec2 chord = b - a;
    const double chord_len = length(chord);
    double dev = 0, farthest = -1;
    worst = 0;
    Vec2 dir;
    if (direction_at && direction_at(0.5 * (a + b), dir)) dev = line_angle(chord, dir);
    for (std::size_t i = 1; i + 1 < line.size(); ++i) {
      if (arc[i] <= sa || arc[i] >= sb) continue;
      if (!direction_at)
        dev = std::max({dev, line_angle(chord, line[i] - line[i - 1]),
                        line_angle(chord, line[i + 1] - line[i])});
      const double off =
          chord_len > 0 ? std::abs(cross(chord, line[i] - a)) / chord_len : length(line[i] - a);
      if (off > farthest) farthest = off, worst = i;
    }
    return dev;
  };
  std::vector<Sample> result = {samples.front()};
  std::vector<std::pair<Sample, Sample>> todo;
  for (std::size_t k = samples.size() - 1; k >= 1; --k)
    todo.push_back({samples[k - 1], samples[k]});
  while (!todo.empty()) {
    const auto [a, b] = todo.back();
    todo.pop_back();
    std::size_t worst = 0;
    if (deviation(a.p, b.p, a.s, b.s, worst) > max_angle && worst > 0) {
      const Sample mid{line[worst], arc[worst]};
      ++out.kept_by_angle;
      todo.push_back({mid, b});
      todo.push_back({a, mid});
      continue;
    }
    result.push_back(b);
  }
  for (const Sample& s : result) out.points.push_back(s.p);
  return out;
}

}  // namespace tl
