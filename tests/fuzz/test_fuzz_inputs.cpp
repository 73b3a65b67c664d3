// Replays every input in tests/data/fuzz/<target>/ through the fuzz target's body: the inputs
// the fuzzers found (crashes, hangs, sanitizer reports — each fixed) and a few hand-made hard
// cases stay covered by the normal suite, under any compiler and under the asan preset.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "fuzz/fuzz_targets.h"

namespace tl {
namespace {

namespace fs = std::filesystem;

int replay(const std::string& target, int (*body)(const uint8_t*, std::size_t)) {
  int count = 0;
  const fs::path dir = fs::path(TL_TEST_DATA) / "fuzz" / target;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (!entry.is_regular_file() || entry.path().filename() == "README.md") continue;
    std::ifstream in(entry.path(), std::ios::binary);
    const std::string bytes{std::istreambuf_iterator<char>(in), {}};
    SCOPED_TRACE(entry.path().string());
    EXPECT_EQ(body(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size()), 0);
    ++count;
  }
  return count;
}

TEST(FuzzInputs, VtkLegacy) {
  EXPECT_GT(replay("vtk_legacy", fuzz::vtk_legacy), 0);
}
TEST(FuzzInputs, Vtu) {
  EXPECT_GT(replay("vtu", fuzz::vtu), 0);
}
TEST(FuzzInputs, Scene) {
  EXPECT_GT(replay("scene", fuzz::scene), 0);
}
TEST(FuzzInputs, Cache) {
  EXPECT_GT(replay("cache", fuzz::cache), 0);
}

}  // namespace
}  // namespace tl
