// The helpers every stage shares: the JSON reader's known keys, invariant checks, the one
// bisection, the table of output kinds, bounding boxes, and the test printers themselves.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/bisect.h"
#include "core/check.h"
#include "core/error.h"
#include "core/hash.h"
#include "core/json_reader.h"
#include "core/output_kinds.h"
#include "field/geometry2.h"

namespace tl {
namespace {

// has() asks without reading: a key only asked about is still unknown to finish(); accept()
// and every value reader make it known. (With the old has(), which marked the key, the first
// expectation fails.)
TEST(JsonReader, HasDoesNotMarkAKeyAsKnown) {
  const nlohmann::json j = {{"layers", 1}, {"width", 2}};
  JsonReader r(j, "", "scene.json");
  EXPECT_TRUE(r.has("layers"));
  int width = 0;
  r.integer("width", width, 0, 10);
  EXPECT_THROW(r.finish(), InputError);  // "layers" was only asked about
  r.accept("layers");
  EXPECT_NO_THROW(r.finish());
  EXPECT_EQ(width, 2);
}

TEST(JsonReader, UnknownKeyNamesTheKeyAndTheFile) {
  const nlohmann::json j = {{"widht", 2}};
  JsonReader r(j, "film", "scene.json");
  int width = 0;
  r.integer("width", width, 0, 10);
  try {
    r.finish();
    FAIL() << "an unknown key was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "scene.json");
    EXPECT_NE(e.place().find("widht"), std::string::npos) << e.what();
  }
}

// A broken invariant is an InternalError naming what should hold and where, never an
// InputError (which the command would print as the user's mistake, with a fix).
// xxh3 is xxHash's XXH3_64bits_withSeed: the published value of the empty input, and the same
// value for the same bytes at any alignment and for every length across the implementation's
// block sizes (a cache file's checksum must not depend on where its bytes sit in memory).
TEST(Hash, Xxh3IsTheLibrarysAndIgnoresAlignment) {
  EXPECT_EQ(xxh3(nullptr, 0), 0x2D06800538D394C2ull);  // xxHash's sanity-check vector
  std::vector<unsigned char> bytes(4096 + 16);
  for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<unsigned char>(mix64(i));
  for (std::size_t n : {1u, 3u, 16u, 17u, 128u, 129u, 240u, 241u, 1024u, 4096u}) {
    const uint64_t at0 = xxh3(bytes.data(), n);
    std::vector<unsigned char> shifted(n + 8);
    for (std::size_t offset = 1; offset < 8; ++offset) {
      std::copy_n(bytes.begin(), n, shifted.begin() + static_cast<std::ptrdiff_t>(offset));
      EXPECT_EQ(xxh3(shifted.data() + offset, n), at0) << n << " bytes at offset " << offset;
    }
    EXPECT_NE(xxh3(bytes.data(), n, 1), at0) << "the seed chains";
    EXPECT_NE(xxh3(bytes.data() + 1, n), at0) << "other bytes, another hash";
  }
}

TEST(Check, BrokenInvariantNamesItselfAndItsPlace) {
  const auto fails = [] { TL_CHECK_MSG(1 + 1 == 3, "arithmetic holds", "seen 2"); };
  EXPECT_THROW(fails(), InternalError);
  try {
    fails();
  } catch (const InternalError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("arithmetic holds"), std::string::npos) << what;
    EXPECT_NE(what.find("1 + 1 == 3"), std::string::npos) << what;
    EXPECT_NE(what.find("test_core.cpp:"), std::string::npos) << what;
    EXPECT_NE(what.find("seen 2"), std::string::npos) << what;
  }
  EXPECT_NO_THROW(TL_CHECK(2 + 2 == 4, "arithmetic holds"));
}

// Against the closed form: the crossing of s ↦ s < 1/3 lies in every bracket, and each step
// halves it.
TEST(Bisect, BracketsTheCrossingAndHalvesEachStep) {
  const auto below = [](double s) { return s < 1.0 / 3; };
  const Bracket b = bisect(0, 1, below, 20);
  EXPECT_LT(b.lo, 1.0 / 3);
  EXPECT_GE(b.hi, 1.0 / 3);
  EXPECT_DOUBLE_EQ(b.hi - b.lo, std::ldexp(1.0, -20));
  // The width bound stops it early; a bracket that cannot shrink further is left as it is.
  const Bracket w = bisect(0, 1, below, 60, 0.1);
  EXPECT_LE(w.hi - w.lo, 0.1);
  EXPECT_GT(w.hi - w.lo, 0.05);
  const Bracket tight = bisect(0, 1, below, 200);
  EXPECT_EQ(std::nextafter(tight.lo, 1.0), tight.hi);
}

TEST(OutputKinds, OneTableForEveryExtension) {
  EXPECT_EQ(output_kind("a/Poster.EXR"), OutputKind::kExr);
  EXPECT_EQ(output_kind("x.tiff"), OutputKind::kTiff);
  EXPECT_EQ(output_kind("x.tif"), OutputKind::kTiff);
  EXPECT_EQ(output_kind("x.svg"), OutputKind::kSvg);
  EXPECT_FALSE(output_kind("x.jpg").has_value());
  EXPECT_FALSE(output_kind("noextension").has_value());
  // A bare extension is a file name with none (as std::filesystem sees ".png"): code that
  // holds an extension compares it with output_format(kind).extension, or keeps the kind.
  EXPECT_FALSE(output_kind(".png").has_value());
  for (const OutputFormat& f : kOutputFormats) {
    EXPECT_EQ(output_kind(std::string("file") + f.extension), f.kind) << f.extension;
    EXPECT_NE(std::string(output_kinds_help()).find(f.extension), std::string::npos)
        << f.extension << " is written but not named in the help";
    EXPECT_FALSE(f.page && f.assembles) << f.extension;  // pages come from the scene
  }
  EXPECT_TRUE(output_format(OutputKind::kPng).preview);
  EXPECT_FALSE(output_format(OutputKind::kExr).preview);
}

TEST(Box2, BoundsAnyRangeOfPoints) {
  const Box2 b = bounding_box(std::vector<Vec2>{{1, -2}, {-3, 5}, {0, 0}});
  EXPECT_EQ(b.lo, (Vec2{-3, -2}));
  EXPECT_EQ(b.hi, (Vec2{1, 5}));
  EXPECT_EQ(b.longer_side(), 7);
  EXPECT_EQ(b.centre(), (Vec2{-1, 1.5}));
  EXPECT_TRUE(Box2{}.empty());
  EXPECT_FALSE(b.empty());
}

// The printers of tests/common/printers.h (included into every test binary) are the ones
// GoogleTest uses: values, not bytes.
TEST(Printers, ProjectStructsPrintTheirValues) {
  EXPECT_EQ(::testing::PrintToString(Vec2{1, 2.5}), "(1, 2.5)");
  EXPECT_EQ(::testing::PrintToString(SymTensor2{1, 2, 3}), "{xx 1, xy 2, yy 3}");
  EXPECT_EQ(::testing::PrintToString(PixelRect{0, 1, 2, 3}), "[0,1,2,3)");
}

}  // namespace
}  // namespace tl
