// stripe_measures.h — what a reader of a stripe figure sees, measured on its pixels (issue 33):
//   - ghost stripes: the share of domain pixels farther than 0.6 periods from a fully dark
//     pixel. Where Eq. 4 blends two levels of one pattern, every other stripe is drawn at part
//     contrast and never reaches full darkness; a pixel between two such stripes is then more
//     than half a period from a full one. One level everywhere: about 0.
//   - dark stripes along a row: runs of pixels darker than halfway between the domain's darkest
//     and brightest (the same picture at two sizes has as many).
// "Fully dark": within 15 % of the luminance range of the darkest domain pixel (the 0.5th
// percentile, so that a few pixels of another layer do not set it). Domain: a cell id, no glyph.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "render/film.h"

namespace tl {

struct StripeMeasures {
  std::size_t domain_pixels = 0;
  double ghost_share = 0;  // of domain pixels, farther than 0.6 periods from a fully dark one
  int middle_row_stripes = 0;
  // Whole periods of the major field's phase channel passed along the rows at 1/10 … 9/10 of
  // the height: a period counts when the phase, from the middle of one period (a quarter
  // period or more from a whole number), reaches the middle of the next, so a phase that runs
  // along a row and wobbles about a stripe centre does not count it twice; a step of half a
  // period or more (a fork's or a degenerate point's cut) starts the count afresh. Nine rows,
  // so that a fork met by one row at one size and not the other (rows of two sizes never
  // coincide) moves the sum little.
  int row_phase_periods = 0;
};

inline double pixel_luminance(const FilmPixel& p) {
  return 0.2126 * p.r + 0.7152 * p.g + 0.0722 * p.b;
}

inline StripeMeasures measure_stripes(const FilmBand& film, double period_px) {
  const int w = film.rect.width(), h = film.rect.height();
  const auto domain = [&](int x, int y) {
    const FilmPixel& p = film.at(film.rect.x0 + x, film.rect.y0 + y);
    return p.cell_id != kNoCell && p.glyph_id == kNoCell;
  };
  const auto lum = [&](int x, int y) {
    return pixel_luminance(film.at(film.rect.x0 + x, film.rect.y0 + y));
  };
  std::vector<double> values;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (domain(x, y)) values.push_back(lum(x, y));
  StripeMeasures m;
  m.domain_pixels = values.size();
  if (values.size() < 100) return m;
  std::sort(values.begin(), values.end());
  const double lo = values[values.size() / 200],
               hi = values[values.size() - 1 - values.size() / 200];
  const double dark = lo + 0.15 * (hi - lo), half = 0.5 * (lo + hi);
  std::vector<char> is_dark(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), 0);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      is_dark[static_cast<std::size_t>(y) * w + x] = domain(x, y) && lum(x, y) <= dark;
  // Offsets within 0.6 periods, nearest first (most pixels stop at the first few).
  const double radius = 0.6 * period_px;
  const int r = static_cast<int>(std::ceil(radius));
  std::vector<std::pair<int, int>> offsets;
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx)
      if (dx * dx + dy * dy <= radius * radius) offsets.push_back({dx, dy});
  std::sort(offsets.begin(), offsets.end(), [](auto a, auto b) {
    return a.first * a.first + a.second * a.second < b.first * b.first + b.second * b.second;
  });
  std::size_t far = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      if (!domain(x, y)) continue;
      bool near = false;
      for (const auto& [dx, dy] : offsets) {
        const int xx = x + dx, yy = y + dy;
        if (xx < 0 || yy < 0 || xx >= w || yy >= h) continue;
        if (is_dark[static_cast<std::size_t>(yy) * w + xx]) {
          near = true;
          break;
        }
      }
      far += !near;
    }
  m.ghost_share = static_cast<double>(far) / static_cast<double>(values.size());
  bool in = false;
  for (int x = 0; x < w; ++x) {
    const bool d = domain(x, h / 2) && lum(x, h / 2) < half;
    m.middle_row_stripes += d && !in, in = d;
  }
  for (int row = 1; row <= 9; ++row) {
    const int y = row * h / 10;
    bool known = false;
    double previous = 0, period = 0;  // the phase at the last pixel; the period it was last in
    for (int x = 0; x < w; ++x) {
      if (!domain(x, y)) {
        known = false;
        continue;
      }
      const double u = film.at(film.rect.x0 + x, film.rect.y0 + y).phase_major;
      if (known && std::abs(u - previous) >= 0.5) known = false;  // a cut
      previous = u;
      const double whole = std::floor(u), fraction = u - whole;
      if (fraction < 0.25 || fraction > 0.75) continue;
      if (known) m.row_phase_periods += static_cast<int>(std::abs(whole - period));
      period = whole, known = true;
    }
  }
  return m;
}

}  // namespace tl
