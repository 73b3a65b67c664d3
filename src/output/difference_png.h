// difference_png.h — a picture of where two renders differ (`tensorloom compare --diff d.png`):
//   black     the same
//   blue      colour within the tolerance (darker: closer), brighter as it nears it
//   red → yellow  colour beyond the tolerance, yellow at 16× it and above (log scale)
//   magenta   colour within the tolerance but a data channel beyond its own
// Written whole or not at all (a temporary, renamed: core/atomic_file.h).
#pragma once

#include <string>

#include "output/exr_compare.h"

namespace tl {

// Throws InputError naming `path` when it cannot be written.
void write_difference_png(const DifferenceMap& map, const std::string& path);

}  // namespace tl
