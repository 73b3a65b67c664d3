#include "shading/layer_params.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <string>
#include <vector>

#include "core/error.h"

namespace tl {

Rgba read_rgba(JsonReader& r, const char* key, Rgba value) {
  std::vector<double> v;
  r.number_list(key, v, 4);
  if (v.empty()) return value;
  if (v[0] < 0 || v[1] < 0 || v[2] < 0 || v[3] < 0 || v[3] > 1)
    throw InputError("", r.path() + "." + key,
                     "expected linear RGBA, colour at least 0 and alpha in [0, 1]",
                     "e.g. [1, 1, 1, 1]");
  return opaque({v[0], v[1], v[2]}, v[3]);
}

// "mapping": {a, sigma} of Eq. 2, with a > |σ|.
void read_mapping(JsonReader& r, EigenvalueMapping& mapping) {
  JsonReader m = r.object("mapping");
  m.number("a", mapping.a, -1e300, 1e300);
  m.number("sigma", mapping.sigma, -1e300, 1e300);
  m.finish();
  mapping.validate((r.path() + ".mapping").c_str());
}

void read_pattern_scale(JsonReader& r, PatternScale& scale, const LayerReadContext& context) {
  read_period(r, scale.period_px, context.dpi);
  r.number("period_domain", scale.period_domain, 0, 1, true);
  if (scale.period_domain > 0 && (r.has("period_px") || r.has("period_mm")))
    throw InputError("", r.path() + ".period_domain",
                     "give one of period_px, period_mm and period_domain", "");
  std::string frequency = scale.frequency == FrequencyMode::kEven ? "even" : "eigenvalue";
  r.string("frequency", frequency, {"even", "eigenvalue"});
  scale.frequency = frequency == "even" ? FrequencyMode::kEven : FrequencyMode::kEigenvalue;
  read_mapping(r, scale.mapping);
  std::string levels = scale.levels == LevelChoice::kOne     ? "one"
                       : scale.levels == LevelChoice::kBlend ? "blend"
                                                             : "auto";
  r.string("levels", levels, {"auto", "one", "blend"});
  scale.levels = levels == "one"     ? LevelChoice::kOne
                 : levels == "blend" ? LevelChoice::kBlend
                                     : LevelChoice::kAuto;
}

// A period on screen: "period_px", or "period_mm" at the film's dpi (posters).
void read_period(JsonReader& r, double& period_px, double dpi) {
  r.number("period_px", period_px, 0.5, 1e6);
  double mm = 0;
  r.number("period_mm", mm, 0, 1e4, true);
  if (mm > 0) {
    if (r.has("period_px"))
      throw InputError("", r.path() + ".period_mm", "give period_px or period_mm, not both", "");
    period_px = std::max(0.5, mm / 25.4 * dpi);
  }
}

Rgb read_rgb(JsonReader& r, const char* key, Rgb value) {
  std::vector<double> c;
  r.number_list(key, c, 3);
  if (c.empty()) return value;
  if (c[0] < 0 || c[1] < 0 || c[2] < 0)
    throw InputError("", r.path() + "." + key, "expected linear RGB, each at least 0",
                     "e.g. [0.8, 0.1, 0.1]");
  return {c[0], c[1], c[2]};
}

ColorMap read_color_map(JsonReader& r, ColorMap value) {
  std::string name;
  r.string("map", name,
           std::vector<std::string>(std::begin(kColorMapNames), std::end(kColorMapNames)));
  if (!name.empty()) parse_color_map(name, value);
  return value;
}

// "scalar": one of the tensor scalars (left unchanged when absent).
void read_scalar_name(JsonReader& r, Scalar& out) {
  std::string scalar;
  r.string("scalar", scalar, scalar_names());
  if (!scalar.empty()) parse_scalar(scalar, out);
}

// "range": "auto" or [lo, hi] with lo < hi (left unchanged when absent).
void read_range(JsonReader& r, bool& auto_range, double& lo, double& hi) {
  r.accept("range");  // read below in one of two forms, when present
  if (!r.has("range")) return;
  std::string text;
  try {
    r.string("range", text, {"auto"});
    auto_range = true;
  } catch (const InputError&) {  // not the string "auto": it must be [lo, hi]
    std::vector<double> range;
    r.number_list("range", range, 2);
    if (range[0] >= range[1])
      throw InputError("", r.path() + ".range", "expected [lo, hi] with lo < hi, or \"auto\"", "");
    auto_range = false, lo = range[0], hi = range[1];
  }
}

}  // namespace tl
