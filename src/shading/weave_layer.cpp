#include "shading/weave_layer.h"

#include "core/error.h"

#include <cmath>
#include <numbers>

namespace tl {

Rgba weave_pattern(const WeaveLayer& layer, double a, double b, const Rgb& major_color,
                   const Rgb& minor_color) {
  const double i = std::floor(a), j = std::floor(b);
  const double fa = a - i, fb = b - j;  // position inside the lattice cell
  const double half = 0.5 * layer.thread_width;
  // Across-thread offsets in [−1, 1] (0 on the thread's axis); > 1 means off the thread.
  const double across_major = std::abs(fb - 0.5) / half;  // the major thread: a band of t
  const double across_minor = std::abs(fa - 0.5) / half;  // the minor thread: a band of s
  const bool on_major = across_major <= 1, on_minor = across_minor <= 1;
  if (!on_major && !on_minor) return layer.background;
  const long long k = static_cast<long long>(i + j);
  const bool major_on_top =
      layer.twill >= 2 ? ((k % layer.twill) + layer.twill) % layer.twill != 0 : (k & 1) == 0;
  const bool major = on_major && (!on_minor || major_on_top);
  const double across = major ? across_major : across_minor;
  // Along the thread it rises over the crossing it covers and dips towards the next one.
  const double along = major ? fa : fb;
  const double bulge = std::sqrt(std::max(0.0, 1 - across * across));
  const double undulation = 0.75 + 0.25 * std::sin(std::numbers::pi * along);
  const double light = (0.25 + 0.75 * bulge) * undulation;
  return opaque(light * (major ? major_color : minor_color));
}

Rgba shade(const WeaveLayer& layer, const ShadingPoint& p) {
  const PatternFrame f = pattern_frame(p, layer.coordinates, layer.scale);
  const FrequencyLevels ls = frame_levels(f, true, layer.scale);
  const FrequencyLevels lt = frame_levels(f, false, layer.scale);
  const Rgb major = layer.major_color.at(p), minor = layer.minor_color.at(p);
  return blend_levels<Rgba>(ls, lt, [&](double ns, double nt) {
    return weave_pattern(layer, f.uv.x * ns + f.centre, f.uv.y * nt + f.centre, major, minor);
  });
}

void read_params(JsonReader& r, WeaveLayer& w, const LayerReadContext& context) {
  read_pattern_scale(r, w.scale, context);
  read_pattern_coordinates(r, w.coordinates);
  r.number("thread_width", w.thread_width, 0, 1, true);
  r.integer("twill", w.twill, 0, 16);
  if (w.twill == 1)
    throw InputError("", r.path() + ".twill", "expected 0 (plain) or a twill of 2 or more", "");
  read_pattern_color(r, "major_color", w.major_color);
  read_pattern_color(r, "minor_color", w.minor_color);
  w.background = read_rgba(r, "background", w.background);
}

}  // namespace tl
