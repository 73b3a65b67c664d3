// side_by_side: both steps run and keep their results; with two errors the first step's is the
// one reported, also when the second step throws first.
#include <gtest/gtest.h>

#include <chrono>
#include <stdexcept>
#include <string>
#include <thread>

#include "pipeline/side_by_side.h"

namespace tl {
namespace {

std::string error_of(const auto& run) {
  try {
    run();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no error";
}

TEST(SideBySide, BothStepsRunAndKeepTheirResults) {
  int a = 0, b = 0;
  side_by_side([&] { a = 1; }, [&] { b = 2; });
  EXPECT_EQ(a, 1);
  EXPECT_EQ(b, 2);
}

TEST(SideBySide, TheFirstStepsErrorWinsWhicheverFinishesFirst) {
  for (int k = 0; k < 10; ++k) {
    const std::string e = error_of([] {
      side_by_side(
          [] {
            std::this_thread::sleep_for(std::chrono::milliseconds(5));  // the second throws first
            throw std::runtime_error("first");
          },
          [] { throw std::runtime_error("second"); });
    });
    EXPECT_EQ(e, "first");
  }
}

TEST(SideBySide, ASecondStepsErrorIsReportedAfterTheFirstStepFinished) {
  bool first_done = false;
  const std::string e = error_of([&] {
    side_by_side([&] { first_done = true; }, [] { throw std::runtime_error("second"); });
  });
  EXPECT_EQ(e, "second");
  EXPECT_TRUE(first_done);
}

}  // namespace
}  // namespace tl
