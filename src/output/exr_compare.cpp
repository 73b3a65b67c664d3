#include "output/exr_compare.h"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "core/error.h"
#include "output/exr_reader.h"
#include "output/flip.h"
#include "render/film.h"

namespace tl {
namespace {

// The channels of a film pixel both files hold: colour always, the data channels if both do.
struct ChannelSlot {
  std::size_t offset;
  ChannelType type;
};

void check_comparable(const ExrHeader& a, const ExrHeader& b, const std::string& fa,
                      const std::string& fb) {
  const std::string both = fa + " and " + fb;
  if (a.width != b.width || a.height != b.height)
    throw InputError(both, "",
                     "the images have other sizes (" + std::to_string(a.width) + "x" +
                         std::to_string(a.height) + ", " + std::to_string(b.width) + "x" +
                         std::to_string(b.height) + ")",
                     "render both at one size");
  if (!(a.window == b.window))
    throw InputError(both, "dataWindow", "the images hold other crops", "compare like crops");
  if (a.data_channels != b.data_channels)
    throw InputError(both, "channels", "one has the data channels and the other not",
                     "render both with the same film.data_channels");
  if (a.extra_channels != b.extra_channels || a.scalar_channels != b.scalar_channels)
    throw InputError(both, "channels",
                     "the images hold other extra channels (trajectory.id, scalars)",
                     "render both from scenes that draw the same kinds of lines");
}

double difference(const FilmPixel& p, const FilmPixel& q, const ChannelSlot& c) {
  const char* a = reinterpret_cast<const char*>(&p) + c.offset;
  const char* b = reinterpret_cast<const char*>(&q) + c.offset;
  if (c.type == ChannelType::kUint) {
    uint32_t u, v;
    std::memcpy(&u, a, 4), std::memcpy(&v, b, 4);
    return u == v ? 0 : 1;  // an id changed
  }
  float u, v;
  std::memcpy(&u, a, 4), std::memcpy(&v, b, 4);
  if (u == v) return 0;  // equal infinities too
  const double d = std::abs(static_cast<double>(u) - static_cast<double>(v));
  return std::isnan(d) ? INFINITY : d;
}

std::vector<ChannelDifference> channels_of(const ExrHeader& h, const ComparisonSettings& s,
                                           std::vector<ChannelSlot>& slots) {
  std::vector<ChannelDifference> out;
  const char* colour[] = {"R", "G", "B", "A"};
  const std::size_t colour_offset[] = {offsetof(FilmPixel, r), offsetof(FilmPixel, g),
                                       offsetof(FilmPixel, b), offsetof(FilmPixel, a)};
  for (int k = 0; k < 4; ++k) {
    out.push_back({colour[k], true, false, s.colour_tolerance});
    slots.push_back({colour_offset[k], ChannelType::kFloat});
  }
  if (h.data_channels)
    for (const DataChannel& c : kDataChannels) {
      out.push_back({c.name, false, c.type == ChannelType::kUint,
                     c.type == ChannelType::kUint ? 0.0 : s.data_tolerance});
      slots.push_back({c.offset, c.type});
    }
  for (const DataChannel& c : extra_channels_of(h)) {  // ids: exact
    out.push_back({c.name, false, true, 0.0});
    slots.push_back({c.offset, c.type});
  }
  for (const auto& [name, tolerance] : s.tolerance) {
    const auto it = std::find_if(out.begin(), out.end(),
                                 [&](const ChannelDifference& c) { return c.name == name; });
    if (it == out.end())
      throw InputError("", "--tolerance " + name, "no such channel in these files",
                       "name one of R, G, B, A or a data channel (film.h)");
    it->tolerance = tolerance;
  }
  return out;
}

void append_colour(const FilmBand& band, LinearRgbImage& image) {
  for (const FilmPixel& p : band.pixels) image.rgb.insert(image.rgb.end(), {p.r, p.g, p.b});
}

FlipSummary summarize_flip(const std::vector<float>& errors) {
  FlipSummary s;
  s.computed = true;
  for (float e : errors) s.mean += e, s.max = std::max(s.max, double(e));
  if (!errors.empty()) s.mean /= static_cast<double>(errors.size());
  return s;
}

}  // namespace

double ChannelDifference::rms() const {
  return pixels ? std::sqrt(sum_sq / static_cast<double>(pixels)) : 0;
}

bool Comparison::same() const {
  return std::all_of(channels.begin(), channels.end(),
                     [](const ChannelDifference& c) { return c.passes; });
}

Comparison compare_exrs(const std::string& a, const std::string& b,
                        const ComparisonSettings& settings) {
  ExrReader ra(a), rb(b);
  const ExrHeader &ha = ra.header(), &hb = rb.header();
  check_comparable(ha, hb, a, b);
  Comparison result;
  std::vector<ChannelSlot> slots;
  result.channels = channels_of(ha, settings, slots);
  const PixelRect& w = ha.window;
  DifferenceMap& map = result.map;
  if (settings.difference_map) {
    map.width = w.width(), map.height = w.height();
    map.colour.assign(static_cast<std::size_t>(map.width) * map.height, 0.0f);
    map.data.assign(map.colour.size(), 0);
  }
  const double colour_unit = settings.colour_tolerance > 0 ? settings.colour_tolerance : 1e-9;
  const bool flip = static_cast<double>(w.width()) * w.height() <= settings.flip_max_pixels;
  LinearRgbImage test{w.width(), w.height(), {}}, reference = test;
  if (flip) {
    test.rgb.reserve(3 * static_cast<std::size_t>(w.width()) * w.height());
    reference.rgb.reserve(test.rgb.capacity());
  }
  FilmBand pa, pb;
  for (int y = w.y0; y < w.y1; y += 64) {
    pa.rect = pb.rect = {w.x0, y, w.x1, std::min(w.y1, y + 64)};
    ra.read_band(pa);
    rb.read_band(pb);
    const std::size_t first =
        static_cast<std::size_t>(y - w.y0) * static_cast<std::size_t>(w.width());
    if (flip) append_colour(pa, test), append_colour(pb, reference);
    for (std::size_t i = 0; i < pa.pixels.size(); ++i)
      for (std::size_t k = 0; k < slots.size(); ++k) {
        ChannelDifference& c = result.channels[k];
        const double d = difference(pa.pixels[i], pb.pixels[i], slots[k]);
        c.max_abs = std::max(c.max_abs, d);
        c.sum_abs += d, c.sum_sq += d * d;
        c.over += d > c.tolerance;
        ++c.pixels;
        if (!settings.difference_map) continue;
        if (c.colour)
          map.colour[first + i] =
              std::max(map.colour[first + i], static_cast<float>(std::min(d / colour_unit, 1e30)));
        else if (d > c.tolerance)
          map.data[first + i] = 1;
      }
  }
  if (flip) result.flip = summarize_flip(flip_errors(reference, test));
  for (ChannelDifference& c : result.channels)
    c.passes = c.colour && !settings.tolerance.count(c.name)
                   ? c.fraction_over() <= settings.colour_fraction
                   : c.over == 0 || c.fraction_over() <= settings.data_fraction;
  return result;
}

}  // namespace tl
