// field_bench — what a built-in field costs to generate, sample and write.
//
//   build/tools/bench/field_bench [resolution ...]     (default: 129 257 513)
//
// For the two-point load cut at z = 0.5, prints per resolution: generation seconds, the
// peak resident memory of the process so far (MB), the point-location rate, and the .vtu
// write time and size. A plain program, not a test: figures are for reading, not asserting.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <random>

#include "common/bench_args.h"
#include "common/process_stats.h"
#include "field/point_locator.h"
#include "sources/plane_cut.h"
#include "sources/vtu_writer.h"

using tl::peak_rss_mb;
using tl::seconds_since;

int main(int argc, char** argv) {
  const tl::BenchArgs args(argc, argv, "field_bench [resolution ...] (default: 129 257 513)",
                           "built-in field: generation, point location and .vtu writing");
  std::vector<int> sizes;
  for (int i = 1; i < argc; ++i) sizes.push_back(args.integer(i, 0, 2, 16385));
  if (sizes.empty()) sizes = {129, 257, 513};
  const auto dir = std::filesystem::temp_directory_path();
  std::printf("%-8s %10s %10s %12s %10s %10s %12s\n", "grid", "gen s", "peak MB", "locate M/s",
              "write s", "file MB", "field MB");
  for (int n : sizes) {
    const auto t0 = std::chrono::steady_clock::now();
    const tl::TensorField2 f =
        tl::sample_plane_cut(tl::two_point_load(), tl::parse_axis_plane("z=0.5", 1.0), n, n);
    const double gen = seconds_since(t0);
    const double field_mb =
        static_cast<double>(f.mesh.points.size() * (sizeof(tl::Vec2) + sizeof(tl::SymTensor2)) +
                            f.mesh.triangles.size() * 12) /
        1e6;

    const tl::PointLocator locator(f.mesh);
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<double> u(-1, 1);
    const int queries = 1'000'000;
    int found = 0;
    const auto t1 = std::chrono::steady_clock::now();
    for (int q = 0; q < queries; ++q)
      found += tl::interpolate(f, locator, {u(rng), u(rng)}).has_value();
    const double locate = queries / seconds_since(t1) / 1e6;

    const auto path = dir / ("field_bench_" + std::to_string(n) + ".vtu");
    const auto t2 = std::chrono::steady_clock::now();
    tl::write_vtu(f, path.string());
    const double write = seconds_since(t2);
    const double file_mb = static_cast<double>(std::filesystem::file_size(path)) / 1e6;
    std::filesystem::remove(path);
    std::printf("%-8s %10.3f %10.1f %12.2f %10.3f %10.1f %12.1f%s\n",
                (std::to_string(n) + "^2").c_str(), gen, peak_rss_mb(), locate, write, file_mb,
                field_mb, found == queries ? "" : "  (queries missed!)");
  }
  return 0;
}
