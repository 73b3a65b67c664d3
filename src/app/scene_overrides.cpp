#include "app/scene_overrides.h"

#include <fmt/core.h>

#include "core/error.h"

namespace tl {

std::vector<std::string> scene_overrides(const std::vector<std::string>& sets, int spp,
                                         const std::string& size, const std::string& crop) {
  std::vector<std::string> overrides = sets;
  if (spp > 0) overrides.push_back("film.spp=" + std::to_string(spp));
  if (!size.empty()) {  // "W x H" → film.width / film.height
    const std::size_t x = size.find('x');
    const auto whole = [](const std::string& s) {
      return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
    };
    if (x == std::string::npos || !whole(size.substr(0, x)) || !whole(size.substr(x + 1)))
      throw InputError("", "--size '" + size + "'", "expected WxH in pixels",
                       "e.g. --size 1920x1080");
    overrides.push_back("film.width=" + size.substr(0, x));
    overrides.push_back("film.height=" + size.substr(x + 1));
  }
  if (!crop.empty()) overrides.push_back("film.crop=[" + crop + "]");
  return overrides;
}

std::string seconds_text(double s) {
  return s < 60 ? fmt::format("{:.1f} s", s)
                : fmt::format("{}:{:02d} min", int(s) / 60, int(s) % 60);
}

}  // namespace tl
