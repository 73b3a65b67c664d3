// Writing .vtu and reading it back gives the identical field, frame and generator metadata.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/same_field.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "sources/plane_cut.h"
#include "sources/read_field.h"
#include "sources/vtu_writer.h"

namespace tl {
namespace {

namespace fs = std::filesystem;

fs::path temp_dir() {
  const fs::path d = fs::temp_directory_path() / ("tensorloom-test-" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

TEST(VtuRoundTrip, IdenticalFieldFrameAndMetadata) {
  const CubeLoadCase c = two_point_load(2.0, 0.25, 0.4);
  const TensorField2 f = sample_plane_cut(c, parse_axis_plane("y=0.3", 1.0), 21, 13);
  const fs::path path = temp_dir() / "roundtrip.vtu";
  write_vtu(f, path.string());
  const TensorField2 g = read_tensor_field(path.string());
  testing::expect_same_field(g, f);
  EXPECT_EQ(g.frame.origin.y, 0.3);
  EXPECT_EQ(g.frame.e2.z, 1.0);
  // The generator's parameters travel as field data.
  bool found_loads = false;
  for (const FieldMetadata& m : g.metadata) {
    if (m.name != "tensorloom.loads") continue;
    found_loads = true;
    ASSERT_EQ(m.values.size(), 6u);
    EXPECT_EQ(m.values[0], -0.4);
    EXPECT_EQ(m.values[2], 2.0);
    EXPECT_EQ(m.values[5], -2.0);
  }
  EXPECT_TRUE(found_loads);
  fs::remove_all(path.parent_path());
}

TEST(AtomicFile, FailedWriteLeavesThePreviousFile) {
  const fs::path path = temp_dir() / "out.txt";
  write_file_atomically(path.string(), [](std::ostream& o) { o << "first"; });
  EXPECT_THROW(write_file_atomically(path.string(),
                                     [](std::ostream& o) {
                                       o << "partial";
                                       throw InputError("", "", "interrupted");
                                     }),
               InputError);
  std::ifstream in(path);
  std::string content;
  std::getline(in, content);
  EXPECT_EQ(content, "first");
  EXPECT_FALSE(fs::exists(temporary_name_for(path.string())));
  EXPECT_THROW(write_file_atomically("/nonexistent-dir/x.vtu", [](std::ostream&) {}), InputError);
  fs::remove_all(path.parent_path());
}

}  // namespace
}  // namespace tl
