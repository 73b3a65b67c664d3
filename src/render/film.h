// film.h — the pixels a render produces: colour plus data channels, in bands of rows.
//
//   channel     type   meaning (data channels come from the pixel-centre sample only and are
//                      never averaged; where that sample misses the domain they hold the
//                      "none" values)
//   R, G, B, A  half   linear colour, premultiplied by alpha (coverage × layer opacity)
//   cell.id     uint   the cell (Segmentation::cells id); none: 0xFFFFFFFF
//   glyph.id    uint   the glyph hit at the centre (index into the scene's glyphs); none:
//                      0xFFFFFFFF. Where a glyph is hit the tensor channels are the glyph's
//                      tensor, s, t, etaS, etaT are 0 and Z is the glyph's depth
//   tauR, tau   float  relative and maximum shear (Eq. 1); none: 0
//   lambda1/2   float  major and minor eigenvalue; none: 0
//   s, t        float  the cell's texture coordinates; none: 0
//   etaS, etaT  float  Eq. 3 per pixel (|∇s|, |∇t| in units per pixel); none: 0
//   phase.major float  the global stripe phase of the major / minor field (phase/stripe_phase.h)
//   phase.minor        in periods of its base frequency: whole numbers are stripe centres; it
//                      flips sign and jumps by whole periods only along the cut from a
//                      degenerate point or fork. none (or not solved: no layer uses it): 0
//   Z           float  depth along the camera axis; none: +infinity
//
// Extra channels, in an EXR only where the scene draws what they tell (kExtraChannels):
//   trajectory.id  uint  the trajectory drawn at the pixel centre (its index among the scene's
//                        trajectories, the topmost trajectories layer's; `segment
//                        --trajectories` numbers them alike); none: 0xFFFFFFFF
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string_view>
#include <vector>

namespace tl {

inline constexpr uint32_t kNoCell = 0xFFFFFFFFu;

struct FilmPixel {
  float r = 0, g = 0, b = 0, a = 0;
  uint32_t cell_id = kNoCell;
  uint32_t glyph_id = kNoCell;
  float tau_r = 0, tau = 0, lambda1 = 0, lambda2 = 0, s = 0, t = 0, eta_s = 0, eta_t = 0;
  float phase_major = 0, phase_minor = 0;
  float z = std::numeric_limits<float>::infinity();
  uint32_t trajectory_id = kNoCell;
};

// Half-open pixel bounds [x0, x1) × [y0, y1) in full-image coordinates (y down).
struct PixelRect {
  int x0 = 0, y0 = 0, x1 = 0, y1 = 0;
  int width() const { return x1 - x0; }
  int height() const { return y1 - y0; }
  bool contains(int x, int y) const { return x >= x0 && x < x1 && y >= y0 && y < y1; }
  bool operator==(const PixelRect&) const = default;
};

// Rows of the render window, all of its columns.
struct FilmBand {
  PixelRect rect;
  std::vector<FilmPixel> pixels;  // row-major over rect

  FilmPixel& at(int x, int y) { return pixels[index(x, y)]; }
  const FilmPixel& at(int x, int y) const { return pixels[index(x, y)]; }
  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y - rect.y0) * static_cast<std::size_t>(rect.width()) +
           static_cast<std::size_t>(x - rect.x0);
  }
};

// The data channels an output may carry, in this order, with their FilmPixel members.
enum class ChannelType { kHalf, kFloat, kUint };
struct DataChannel {
  const char* name;
  ChannelType type;
  std::size_t offset;  // of the member in FilmPixel
};
inline constexpr DataChannel kDataChannels[] = {
    {"cell.id", ChannelType::kUint, offsetof(FilmPixel, cell_id)},
    {"glyph.id", ChannelType::kUint, offsetof(FilmPixel, glyph_id)},
    {"tauR", ChannelType::kFloat, offsetof(FilmPixel, tau_r)},
    {"tau", ChannelType::kFloat, offsetof(FilmPixel, tau)},
    {"lambda1", ChannelType::kFloat, offsetof(FilmPixel, lambda1)},
    {"lambda2", ChannelType::kFloat, offsetof(FilmPixel, lambda2)},
    {"s", ChannelType::kFloat, offsetof(FilmPixel, s)},
    {"t", ChannelType::kFloat, offsetof(FilmPixel, t)},
    {"etaS", ChannelType::kFloat, offsetof(FilmPixel, eta_s)},
    {"etaT", ChannelType::kFloat, offsetof(FilmPixel, eta_t)},
    {"phase.major", ChannelType::kFloat, offsetof(FilmPixel, phase_major)},
    {"phase.minor", ChannelType::kFloat, offsetof(FilmPixel, phase_minor)},
    {"Z", ChannelType::kFloat, offsetof(FilmPixel, z)},
};

// Whether `name` is one of the data channels above (a scalar written as a channel of its own
// must not repeat one: lambda1, lambda2, tau, tauR).
inline bool is_data_channel(std::string_view name) {
  for (const DataChannel& c : kDataChannels)
    if (name == c.name) return true;
  return false;
}

// The extra channels (see the table above): written and read only where a header names them.
inline constexpr DataChannel kExtraChannels[] = {
    {"trajectory.id", ChannelType::kUint, offsetof(FilmPixel, trajectory_id)},
};

}  // namespace tl
