// memory_estimate.h — refusals before work whose memory grows with a number the user gave
// (a built-in field's resolution, a mesh's size): the estimate against this machine's
// physical memory, so that a run that cannot fit says so at once instead of swapping for
// minutes or being killed.
//
//   check_memory_estimate(1.2e3 * vertices, "scene.json", "field.builtin.resolution",
//                         "preparing a 16385² field", "lower the resolution");
#pragma once

#include <string>

namespace tl {

// The machine's physical memory in bytes (sysconf); 0 when it cannot be told.
double physical_memory_bytes();

// Throws InputError naming `file` and `place` when `bytes` exceeds the physical memory.
void check_memory_estimate(double bytes, const std::string& file, const std::string& place,
                           const std::string& what, const std::string& fix);

}  // namespace tl
