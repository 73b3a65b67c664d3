#include "figure/ticks.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

namespace tl {

double nice_number(double x, bool round) {
  const double exponent = std::floor(std::log10(x));
  const double power = std::pow(10.0, exponent);
  const double f = x / power;  // in [1, 10)
  double nice;
  if (round)
    nice = f < 1.5 ? 1 : f < 3 ? 2 : f < 7 ? 5 : 10;
  else
    nice = f <= 1 ? 1 : f <= 2 ? 2 : f <= 5 ? 5 : 10;
  return nice * power;
}

Ticks nice_ticks(double lo, double hi, int target) {
  Ticks t;
  if (!(hi > lo) || !std::isfinite(lo) || !std::isfinite(hi)) {
    t.values = {lo};
    return t;
  }
  target = std::max(target, 2);
  t.step = nice_number((hi - lo) / (target - 1), true);
  const double eps = 1e-9 * t.step;
  for (double k = std::ceil((lo - eps) / t.step); k * t.step <= hi + eps; k += 1)
    t.values.push_back(k == 0 ? 0.0 : k * t.step);
  if (t.values.size() < 2) {  // a range narrower than its nice step: finer steps
    t.step = nice_number((hi - lo) / target, false) / 2;
    t.values.clear();
    for (double k = std::ceil((lo - eps) / t.step); k * t.step <= hi + eps; k += 1)
      t.values.push_back(k == 0 ? 0.0 : k * t.step);
  }
  t.decimals = std::max(0, static_cast<int>(-std::floor(std::log10(t.step) + 1e-9)));
  return t;
}

namespace {

std::string superscript(int n) {
  static const char* digits[] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
  std::string s = n < 0 ? "⁻" : "";
  for (char c : std::to_string(std::abs(n))) s += digits[c - '0'];
  return s;
}

std::string with_minus(std::string s) {
  if (!s.empty() && s[0] == '-') s = "\u2212" + s.substr(1);
  return s;
}

}  // namespace

std::string tick_label(double value, const Ticks& ticks) {
  const double magnitude = std::max(std::abs(value), ticks.step);
  const bool scientific = magnitude >= 1e5 || (ticks.step > 0 && ticks.step < 1e-3);
  if (value == 0 || std::abs(value) < 1e-9 * ticks.step)  // never "−0.0"
    return scientific ? "0" : fmt::format("{:.{}f}", 0.0, ticks.decimals);
  if (scientific) {
    const int exponent = static_cast<int>(std::floor(std::log10(std::abs(value))));
    const double mantissa = value / std::pow(10.0, exponent);
    // Enough digits to tell neighbouring ticks apart.
    const int digits =
        ticks.step > 0
            ? std::clamp(exponent - static_cast<int>(std::floor(std::log10(ticks.step) + 1e-9)), 0,
                         6)
            : 2;
    std::string m = fmt::format("{:.{}f}", mantissa, digits);
    return with_minus(m + "×10" + superscript(exponent));
  }
  return with_minus(fmt::format("{:.{}f}", value, ticks.decimals));
}

}  // namespace tl
