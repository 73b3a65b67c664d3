// bin_grid.h — the one uniform bin grid of the project: a box cut into nx × ny equal bins, with
// the bin of a coordinate and the bins a box overlaps. What a bin holds is the user's: the
// point locator keeps triangles in compressed rows, the topology overlay and the separatrix
// joiner keep segments per bin.
//
//   BinGrid g = BinGrid::with_bin_size({0, 0}, {1, 1}, 0.25);   // 4 × 4 bins
//   g.for_each_bin({0.1, 0.1}, {0.3, 0.2}, [&](std::size_t bin) { ... });   // bins 0 and 1
//
// Bin coordinates are clamped into the grid (points outside fall into the border bins) and
// computed by one monotonic function, so a query box always meets every bin an overlapping
// item was filed under.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>

#include "field/vec.h"

namespace tl {

class BinGrid {
 public:
  BinGrid() = default;
  // nx × ny bins over the box with corner lo and the given sides (counts clamped to [1, 4096]).
  BinGrid(Vec2 lo, double width, double height, int nx, int ny)
      : lo_(lo), nx_(std::clamp(nx, 1, kMaxBins)), ny_(std::clamp(ny, 1, kMaxBins)) {
    inv_w_ = nx_ / std::max(width, 1e-300);
    inv_h_ = ny_ / std::max(height, 1e-300);
  }
  // Square bins of side `bin` covering [lo, hi] (the last row and column may reach beyond hi).
  static BinGrid with_bin_size(Vec2 lo, Vec2 hi, double bin) {
    BinGrid g;
    g.lo_ = lo;
    g.nx_ = count(hi.x - lo.x, bin), g.ny_ = count(hi.y - lo.y, bin);
    g.inv_w_ = g.inv_h_ = 1.0 / bin;
    return g;
  }

  int nx() const { return nx_; }
  int ny() const { return ny_; }
  std::size_t size() const { return static_cast<std::size_t>(nx_) * ny_; }
  int bin_x(double x) const { return clamp_bin((x - lo_.x) * inv_w_, nx_); }
  int bin_y(double y) const { return clamp_bin((y - lo_.y) * inv_h_, ny_); }
  std::size_t index(int x, int y) const { return static_cast<std::size_t>(y) * nx_ + x; }
  std::size_t bin_of(Vec2 p) const { return index(bin_x(p.x), bin_y(p.y)); }
  // p in bin units from the grid's corner (unclamped): [0, nx] × [0, ny] inside the box.
  Vec2 grid_coordinates(Vec2 p) const { return {(p.x - lo_.x) * inv_w_, (p.y - lo_.y) * inv_h_}; }

  // Calls visit(bin index) for every bin the box [lo, hi] overlaps, row by row.
  template <typename Visit>
  void for_each_bin(Vec2 lo, Vec2 hi, Visit&& visit) const {
    const int x0 = bin_x(lo.x), x1 = bin_x(hi.x), y0 = bin_y(lo.y), y1 = bin_y(hi.y);
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) visit(index(x, y));
  }

 private:
  static constexpr int kMaxBins = 4096;
  Vec2 lo_;
  double inv_w_ = 1, inv_h_ = 1;
  int nx_ = 1, ny_ = 1;

  static int count(double extent, double bin) {
    const double n = std::floor(extent / bin) + 1;
    return n >= kMaxBins ? kMaxBins : n <= 1 || !(n == n) ? 1 : static_cast<int>(n);
  }
  // Clamped in floating point first: a coordinate far outside (or NaN) is no undefined cast.
  static int clamp_bin(double f, int n) {
    if (!(f > 0)) return 0;
    return f >= n - 1 ? n - 1 : static_cast<int>(f);
  }
};

}  // namespace tl
