#include "sources/time_steps.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>

#include "core/error.h"

namespace tl {
namespace {

std::string format_time(double t) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", t);
  return text;
}

std::string list_times(const std::vector<double>& times) {
  std::string s;
  for (std::size_t i = 0; i < times.size(); ++i) {
    if (times.size() > 12 && i == 6) {
      s += ", … (" + std::to_string(times.size() - 12) + " more)";
      i = times.size() - 6;
    }
    s += (s.empty() ? "" : ", ") + format_time(times[i]);
  }
  return s;
}

}  // namespace

std::size_t pick_time_step(const std::vector<double>& times, const std::string& wanted,
                           const std::string& file) {
  if (times.empty()) throw InputError(file, "", "the collection has no time steps", "");
  if (wanted.empty() || wanted == "last") return times.size() - 1;
  if (wanted == "first") return 0;
  double t = 0;
  const auto [end, ec] = std::from_chars(wanted.data(), wanted.data() + wanted.size(), t);
  if (ec != std::errc() || end != wanted.data() + wanted.size() || !std::isfinite(t))
    throw InputError(file, "time '" + wanted + "'", "not a time value, 'first' or 'last'",
                     "pass --time with one of the steps: " + list_times(times));
  const auto [lo, hi] = std::minmax_element(times.begin(), times.end());
  const double tol = 1e-9 * std::max({1.0, std::abs(*lo), std::abs(*hi)});
  for (std::size_t i = times.size(); i-- > 0;)
    if (std::abs(times[i] - t) <= tol) return i;
  throw InputError(file, "time " + wanted, "no step at t = " + wanted,
                   "pass --time with one of the steps: " + list_times(times));
}

std::string time_step_note(const std::vector<double>& times, std::size_t chosen,
                           const std::string& wanted) {
  const bool by_default = wanted.empty() || wanted == "last";
  return std::to_string(times.size()) + " time step" + (times.size() == 1 ? "" : "s") + " (" +
         list_times(times) + "): read t = " + format_time(times[chosen]) +
         (by_default && times.size() > 1 ? " (the last; choose another with --time)" : "");
}

}  // namespace tl
