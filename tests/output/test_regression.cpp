// A small regression render compared with the reference committed in tests/data/render/, with
// idiff's style of tolerance (`idiff -fail 0.016 -failpercent 1`): a pixel fails when a channel
// differs by more than 0.016, the test when more than 1 % of pixels fail or any differs by more
// than 0.25. On failure the new image and an amplified difference are written next to the test
// binary. To accept a deliberate change, rerun with TL_UPDATE_REFERENCES=1 (see README.md,
// "Tests") and commit the new reference.
#include <gtest/gtest.h>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imagebufalgo.h>

#include <cstdlib>
#include <filesystem>

#include "output/preview_writer.h"
#include "render/render_fixture.h"

namespace tl {
namespace {

const std::string kReference = std::string(TL_TEST_DATA) + "/render/two-point-96x80.png";

void write_png(const std::string& path, const FilmBand& film) {
  PreviewWriter png(path, film.rect, "tensorloom regression test");
  png.write_band(film);
  png.commit();
}

TEST(RegressionRender, MatchesTheCommittedReference) {
  const FilmBand film =
      render_window(testing::small_scene().inputs(), testing::small_scene().settings(4));
  if (const char* update = std::getenv("TL_UPDATE_REFERENCES"); update && *update == '1') {
    // Never in CI: a run that rewrites its own reference proves nothing.
    const char* ci = std::getenv("CI");
    ASSERT_FALSE(ci && *ci) << "TL_UPDATE_REFERENCES is refused under CI";
    std::filesystem::create_directories(std::filesystem::path(kReference).parent_path());
    const bool existed = std::filesystem::exists(kReference);
    OIIO::ImageBuf before(kReference);
    const std::string new_path = "regression-two-point-new.png";
    write_png(new_path, film);
    if (existed && before.read()) {
      OIIO::ImageBuf after(new_path);
      after.read();
      const auto cmp = OIIO::ImageBufAlgo::compare(after, before, 0.016f, 0.25f);
      std::printf("changed: %lld pixels beyond 0.016, max difference %.4f at %d,%d\n",
                  static_cast<long long>(cmp.nfail), cmp.maxerror, cmp.maxx, cmp.maxy);
    }
    std::filesystem::copy_file(new_path, kReference,
                               std::filesystem::copy_options::overwrite_existing);
    std::filesystem::remove(new_path);
    std::printf("updated %s (look at it before committing)\n", kReference.c_str());
    return;
  }
  ASSERT_TRUE(std::filesystem::exists(kReference))
      << kReference << " is missing: run with TL_UPDATE_REFERENCES=1 to create it";
  const std::string actual_path = "regression-two-point-actual.png";
  write_png(actual_path, film);
  OIIO::ImageBuf reference(kReference), actual(actual_path);
  ASSERT_TRUE(reference.read() && actual.read()) << OIIO::geterror();
  ASSERT_EQ(reference.spec().width, actual.spec().width);
  ASSERT_EQ(reference.spec().height, actual.spec().height);
  const auto cmp = OIIO::ImageBufAlgo::compare(actual, reference, 0.016f, 0.25f);
  const double failed_percent =
      100.0 * static_cast<double>(cmp.nfail) / (reference.spec().width * reference.spec().height);
  const bool pass = failed_percent <= 1.0 && cmp.maxerror <= 0.25;
  if (!pass) {
    OIIO::ImageBuf diff = OIIO::ImageBufAlgo::absdiff(actual, reference);
    diff = OIIO::ImageBufAlgo::mul(diff, 16.0f);
    diff.write("regression-two-point-diff.png");
  }
  EXPECT_TRUE(pass) << failed_percent << " % of pixels differ by more than 0.016 (max "
                    << cmp.maxerror << " at " << cmp.maxx << "," << cmp.maxy
                    << "); see regression-two-point-{actual,diff}.png in the build folder";
  std::filesystem::remove(actual_path);
}

}  // namespace
}  // namespace tl
