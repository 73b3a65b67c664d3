// line_art.h — flat drawings on the domain plane: poly-lines of a width in pixels (solid or
// dashed) and filled triangles, anti-aliased over one pixel, the same geometry a figure writes
// as vector paths. The trajectories layer (trajectory_layer.h) and the cross glyphs
// (glyphs/cross_glyph.h) are line art.
//
//   LineArt art;
//   art.runs.push_back({{{0, 0}, {1, 0}}, {0.1, 0.1, 0.1}, 2.0});   // a 2-px line
//   index_line_art(art, domain_box);
//   Rgba c = shade_line_art(art, p.position, p.pixel_world);
//
// Widths and dashes are in pixels at the hit (the sample's world-per-pixel size), so marks keep
// their width under any zoom; a dashed run is dash, gap, dash, … from its first point, each dash
// with round caps (as Cairo and SVG stroke it). Where marks overlap, the strongest coverage wins
// (ties to the nearer mark, then the earlier), so the result does not depend on the order marks
// are visited in, and a pixel inside a line shows its nearest segment's colour.
#pragma once

#include <cstdint>
#include <vector>

#include "field/bin_grid.h"
#include "field/geometry2.h"
#include "shading/color.h"

namespace tl {

struct ArtRun {
  std::vector<Vec2> points;  // world
  Rgb color;
  double width_px = 1;
  bool dashed = false;
  int group = 0;      // the caller's grouping (a field, tension or compression)
  uint32_t line = 0;  // the caller's id of the drawing it belongs to
};

struct ArtTriangle {
  Vec2 a, b, c;  // world
  Rgb color;
  int group = 0;
  uint32_t line = 0;
};

inline constexpr uint32_t kNoLine = 0xFFFFFFFFu;

struct LineArt {
  std::vector<ArtRun> runs;
  std::vector<ArtTriangle> triangles;
  double dash_px = 6;  // dash and gap length of dashed runs

  // Filled by index_line_art.
  struct Segment {
    Vec2 a, b;
    uint32_t run;
    double start;  // arc length of a from the run's first point (world)
  };
  std::vector<Segment> segments;
  BinGrid grid;
  std::vector<std::vector<uint32_t>> segment_bins, triangle_bins;
  double widest_px = 1;
};

// Indexes the runs' segments and the triangles in a grid over `domain` (256 bins a side).
void index_line_art(LineArt& art, const Box2& domain);

// The art's colour at a point of the plane: premultiplied, transparent off the marks.
Rgba shade_line_art(const LineArt& art, Vec2 position, double pixel_world);
// The `line` of the mark covering at least half of the pixel there (the strongest), else
// kNoLine: the id a data channel reports.
uint32_t line_art_line_at(const LineArt& art, Vec2 position, double pixel_world);

}  // namespace tl
