// scene_overrides.h — the render options that are shorthands for scene keys (--spp N is
// --set film.spp=N), shared by `render` and `farm` so both read a scene the same way.
#pragma once

#include <string>
#include <vector>

namespace tl {

// --set entries, then --spp (0: none), --size "WxH" ("" : none), --crop "x0,y0,x1,y1" ("").
// Throws InputError for a malformed --size.
std::vector<std::string> scene_overrides(const std::vector<std::string>& sets, int spp,
                                         const std::string& size, const std::string& crop);

std::string seconds_text(double seconds);  // "12.3 s" or "2:05 min"

}  // namespace tl
