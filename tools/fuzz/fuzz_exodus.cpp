// libFuzzer entry point for tl::fuzz::exodus (fuzz_targets.h); run with tools/fuzz.sh.
#include "fuzz/fuzz_targets.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, std::size_t size) {
  return tl::fuzz::exodus(data, size);
}
