#include "shading/noise_layer.h"

#include <cmath>

#include "core/hash.h"
#include "shading/frequency.h"

namespace tl {
namespace {

double lattice(int64_t i, int64_t j, uint64_t salt) {
  const uint64_t h = mix64(mix64(static_cast<uint64_t>(i) * 0x9E3779B97F4A7C15ull ^ salt) ^
                           static_cast<uint64_t>(j));
  return static_cast<double>(h >> 11) * 0x1.0p-53;
}

double quintic(double t) {
  return t * t * t * (t * (t * 6 - 15) + 10);
}

}  // namespace

double value_noise(double x, double y, uint64_t salt) {
  const double fx = std::floor(x), fy = std::floor(y);
  const auto i = static_cast<int64_t>(fx), j = static_cast<int64_t>(fy);
  const double u = quintic(x - fx), v = quintic(y - fy);
  const double a = lattice(i, j, salt), b = lattice(i + 1, j, salt);
  const double c = lattice(i, j + 1, salt), d = lattice(i + 1, j + 1, salt);
  return (1 - v) * ((1 - u) * a + u * b) + v * ((1 - u) * c + u * d);
}

Rgba shade(const NoiseLayer& layer, const ShadingPoint& p) {
  Eta eta = memo_frequency(p, p.per_pixel);
  if (layer.scale.frequency == FrequencyMode::kEigenvalue) {
    const double k = layer.scale.mapping(0.5 * (p.eigen.lambda1 + p.eigen.lambda2));
    eta.s *= k, eta.t *= k;
  }
  const bool one = layer.scale.one_level(false);  // over the cell's (s, t)
  const FrequencyLevels ls = frequency_levels(eta.s, layer.scale.period_px, one);
  const FrequencyLevels lt = frequency_levels(eta.t, layer.scale.period_px, one);
  const uint64_t salt = mix64(p.cell + 0x1234567ull);
  const double n = blend_levels<double>(ls, lt, [&](double ns, double nt) {
    const double x = p.st.x * ns, y = p.st.y * nt;
    return 0.65 * value_noise(x, y, salt) + 0.35 * value_noise(2 * x, 2 * y, salt ^ 0xABCDull);
  });
  const double k = 0.5 + layer.contrast * (n - 0.5);
  return opaque(mix(layer.dark, layer.color, clamp01(k)));
}

void read_params(JsonReader& r, NoiseLayer& n, const LayerReadContext& context) {
  read_pattern_scale(r, n.scale, context);
  n.color = read_rgb(r, "color", n.color);
  n.dark = read_rgb(r, "dark", n.dark);
  r.number("contrast", n.contrast, 0, 1);
}

}  // namespace tl
