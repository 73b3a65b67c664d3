// exr_compare.h — two renders compared channel by channel, as a regression suite asks
// (`tensorloom compare A.exr B.exr`): per channel the largest and mean absolute difference,
// the RMS, and how many pixels differ by more than the channel's tolerance.
//
// Colour (R, G, B, A) passes at Blender's render-test convention: at most 1 % of the pixels
// over 0.016; the data channels are exact unless given a tolerance (absolute, per channel); the
// integer channels (cell.id, glyph.id) are counts of changed ids. Infinities (Z where nothing
// was hit) are equal when both are; a NaN is never.
//
//   Comparison c = compare_exrs("new.exr", "reference.exr", {});
//   if (!c.same()) ...   // c.channels[k].over pixels of channel k differ
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <vector>

namespace tl {

struct ChannelDifference {
  std::string name;
  bool colour = false, integer = false;
  double tolerance = 0;  // per pixel
  double max_abs = 0, sum_abs = 0, sum_sq = 0;
  std::size_t over = 0, pixels = 0;  // pixels beyond the tolerance, pixels compared
  bool passes = true;

  double mean_abs() const { return pixels ? sum_abs / static_cast<double>(pixels) : 0; }
  double rms() const;
  double fraction_over() const {
    return pixels ? static_cast<double>(over) / static_cast<double>(pixels) : 0;
  }
};

struct ComparisonSettings {
  double colour_tolerance = 0.016;          // per pixel and channel
  double colour_fraction = 0.01;            // of the pixels that may exceed it
  std::map<std::string, double> tolerance;  // per channel name: an absolute tolerance
  // For a suite whose references come from another kind of machine (docs/determinism.md):
  // the tolerance of every float data channel not named above, and the fraction of pixels
  // each data channel (ids too) may have beyond its tolerance. Both 0: exact.
  double data_tolerance = 0, data_fraction = 0;
  bool difference_map = false;  // fill Comparison::map
  // Also the perceptual difference of the colour (output/flip.h), up to this many pixels (the
  // two pictures are held whole, 24 bytes a pixel); 0: never.
  double flip_max_pixels = 16.8e6;
};

// LDR-FLIP of the colour (the new render against the reference, premultiplied RGB as over
// black) at flip.h's default viewing: its mean and largest value over the pixels.
struct FlipSummary {
  bool computed = false;
  double mean = 0, max = 0;
};

// Where the two differ, per pixel of the data window (row-major), for a picture of it
// (output/difference_png.h): the largest colour difference in units of the colour tolerance,
// and whether any data channel is beyond its own.
struct DifferenceMap {
  int width = 0, height = 0;
  std::vector<float> colour;        // max over R, G, B, A of |a − b| / colour tolerance
  std::vector<unsigned char> data;  // 1: a data channel differs beyond its tolerance
};

struct Comparison {
  std::vector<ChannelDifference> channels;  // R, G, B, A, then the data channels
  DifferenceMap map;                        // when the settings asked for it
  FlipSummary flip;                         // a = test, b = reference
  bool same() const;
};

// Throws InputError (naming the files and what differs) when the two cannot be compared: not
// tensorloom EXRs, other sizes, data windows or channels; or a tolerance names no channel.
Comparison compare_exrs(const std::string& a, const std::string& b,
                        const ComparisonSettings& settings);

}  // namespace tl
