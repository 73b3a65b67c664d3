// Replays every input in tests/data/fuzz/<target>/ through the fuzz target's body: the inputs
// the fuzzers found (crashes, hangs, sanitizer reports — each fixed) and a few hand-made hard
// cases stay covered by the normal suite, under any compiler and under the asan preset. Each
// input X has X.expected beside it: a text its outcome must contain ("ok" for an input that
// must parse, else a piece of the error message it must give), so a replay fails not only by
// crashing but also when the reader starts accepting or rejecting it for another reason.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include "fuzz/fuzz_targets.h"

namespace tl {
namespace {

namespace fs = std::filesystem;

int replay(const std::string& target, std::string (*outcome)(const uint8_t*, std::size_t)) {
  int count = 0;
  const fs::path dir = fs::path(TL_TEST_DATA) / "fuzz" / target;
  for (const auto& entry : fs::directory_iterator(dir)) {
    const fs::path& path = entry.path();
    if (!entry.is_regular_file() || path.filename() == "README.md" ||
        path.extension() == ".expected")
      continue;
    SCOPED_TRACE(path.string());
    std::ifstream in(path, std::ios::binary);
    const std::string bytes{std::istreambuf_iterator<char>(in), {}};
    const std::string got = outcome(reinterpret_cast<const uint8_t*>(bytes.data()), bytes.size());
    std::ifstream expected_file(path.string() + ".expected");
    std::string expected;
    std::getline(expected_file, expected);
    EXPECT_FALSE(expected.empty())
        << "no " << path.filename().string() << ".expected; the outcome is: " << got;
    EXPECT_NE(got.find(expected), std::string::npos)
        << "expected the outcome to contain \"" << expected << "\", got: " << got;
    ++count;
  }
  return count;
}

TEST(FuzzInputs, VtkLegacy) {
  EXPECT_GT(replay("vtk_legacy", fuzz::vtk_legacy_outcome), 0);
}
TEST(FuzzInputs, Vtu) {
  EXPECT_GT(replay("vtu", fuzz::vtu_outcome), 0);
}
TEST(FuzzInputs, Pvtu) {
  EXPECT_GT(replay("pvtu", fuzz::pvtu_outcome), 0);
}
TEST(FuzzInputs, Scene) {
  EXPECT_GT(replay("scene", fuzz::scene_outcome), 0);
}
TEST(FuzzInputs, Vtp) {
  EXPECT_GT(replay("vtp", fuzz::vtp_outcome), 0);
}
TEST(FuzzInputs, Xdmf) {
  EXPECT_GT(replay("xdmf", fuzz::xdmf_outcome), 0);
}
TEST(FuzzInputs, Pvd) {
  EXPECT_GT(replay("pvd", fuzz::pvd_outcome), 0);
}
TEST(FuzzInputs, Exodus) {
  EXPECT_GT(replay("exodus", fuzz::exodus_outcome), 0);
}
TEST(FuzzInputs, Cache) {
  EXPECT_GT(replay("cache", fuzz::cache_outcome), 0);
}

}  // namespace
}  // namespace tl
