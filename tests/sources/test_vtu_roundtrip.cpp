// Writing .vtu and reading it back gives the identical field, frame and generator metadata.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "common/same_field.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "sources/plane_cut.h"
#include "sources/read_field.h"
#include "sources/vtu_reader.h"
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

TEST(VtuRoundTrip, WorldPointsLieOnTheCutAndReadBackTheField) {
  // `field FILE --cut` writes the cut where it is in the world (to lay it over the solid):
  // points on the plane, the tensor E·T·Eᵀ in world axes; read back, the same field and frame.
  const PlaneCut cut = make_plane_cut({-0.6, -0.5, -0.3}, {1.2, 0, 0.6}, {0, 0.9, 0});
  const TensorField2 f = sample_plane_cut(two_point_load(), cut, 9, 7);
  const fs::path path = temp_dir() / "world.vtu";
  VtuWriteOptions o;
  o.world_points = true;
  write_vtu(f, path.string(), o);
  std::ifstream in(path, std::ios::binary);
  const std::vector<char> bytes((std::istreambuf_iterator<char>(in)), {});
  const VtkDataset ds = read_vtu(bytes, path.string());
  const Vec3 n = cross(f.frame.e1, f.frame.e2);
  const VtkArray* tensor = nullptr;
  for (const VtkArray& a : ds.point_arrays)
    if (a.name == "tensor") tensor = &a;
  ASSERT_NE(tensor, nullptr);
  for (std::size_t i = 0; i < f.mesh.points.size(); ++i) {
    EXPECT_NEAR(length(ds.points[i] - f.frame.to_world(f.mesh.points[i])), 0, 1e-15);
    const double* m = tensor->values.data() + 9 * i;
    const auto apply = [m](Vec3 v) {
      return Vec3{m[0] * v.x + m[1] * v.y + m[2] * v.z, m[3] * v.x + m[4] * v.y + m[5] * v.z,
                  m[6] * v.x + m[7] * v.y + m[8] * v.z};
    };
    EXPECT_NEAR(length(apply(n)), 0, 1e-15);  // nothing out of the plane
    EXPECT_NEAR(dot(f.frame.e1, apply(f.frame.e1)), f.tensors[i].xx, 1e-15);
    EXPECT_NEAR(dot(f.frame.e1, apply(f.frame.e2)), f.tensors[i].xy, 1e-15);
    EXPECT_NEAR(dot(f.frame.e2, apply(f.frame.e2)), f.tensors[i].yy, 1e-15);
  }
  const TensorField2 g = read_tensor_field(path.string());
  EXPECT_EQ(length(g.frame.origin - f.frame.origin) + length(g.frame.e1 - f.frame.e1) +
                length(g.frame.e2 - f.frame.e2),
            0);
  ASSERT_EQ(g.mesh.points.size(), f.mesh.points.size());
  for (std::size_t i = 0; i < f.mesh.points.size(); ++i) {
    EXPECT_NEAR(length(g.mesh.points[i] - f.mesh.points[i]), 0, 1e-14);
    EXPECT_NEAR(g.tensors[i].xx, f.tensors[i].xx, 1e-15);
    EXPECT_NEAR(g.tensors[i].xy, f.tensors[i].xy, 1e-15);
    EXPECT_NEAR(g.tensors[i].yy, f.tensors[i].yy, 1e-15);
  }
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
