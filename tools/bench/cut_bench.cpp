// cut_bench — what cutting a tetrahedral solid by a plane costs (issue 32: 1 M tetrahedra in
// under 2 s, memory linear in the cut).
//
//   build/tools/bench/cut_bench [cubes per side ...]     (default: 28 55: 0.13 M and 1 M tets)
//
// The block [−1, 1]² × [−0.5, 0.5] as n³ cubes of six tetrahedra each, its nodes holding the
// two-point load's Boussinesq stress (9 values, world axes), cut by an oblique plane. Prints
// per size: tetrahedra, the cut's seconds (cut_solid: the section) and the field's seconds
// (to_tensor_field: projection, validation), the cut's triangles, and the peak resident memory
// before and after (MB). A plain program, not a test: figures are for reading, not asserting.
#include <algorithm>
#include <chrono>
#include <cstdio>

#include "common/bench_args.h"
#include "common/process_stats.h"
#include "sources/cube_load.h"
#include "sources/grid_solid.h"
#include "sources/solid_cut.h"

using tl::peak_rss_mb;
using tl::seconds_since;

namespace {

tl::VtkDataset block_of_tetrahedra(int n) {
  tl::VtkDataset ds;
  const tl::CubeLoadCase loads = tl::two_point_load();
  tl::VtkArray stress{"stress", 9, {}};
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        const tl::Vec3 p{2.0 * i / n - 1, 2.0 * j / n - 1, 1.0 * k / n - 0.5};
        ds.points.push_back(p);
        const tl::Stress3 s = loads.stress_at(p);
        stress.values.insert(stress.values.end(),
                             {s.xx, s.xy, s.xz, s.xy, s.yy, s.yz, s.xz, s.yz, s.zz});
      }
  tl::add_grid_tetrahedra(ds, n);
  ds.point_arrays.push_back(std::move(stress));
  return ds;
}

}  // namespace

int main(int argc, char** argv) {
  const tl::BenchArgs args(argc, argv, "cut_bench [cubes per side ...] (default: 28 55)",
                           "plane cut of a tetrahedral solid: section and field");
  std::vector<int> sizes;
  for (int i = 1; i < argc; ++i) sizes.push_back(args.integer(i, 0, 1, 200));
  if (sizes.empty()) sizes = {28, 55};
  std::printf("%-10s %10s %10s %10s %12s %12s\n", "tets", "cut s", "field s", "triangles",
              "MB before", "MB after");
  for (int n : sizes) {
    const tl::VtkDataset solid = block_of_tetrahedra(n);
    const double before = peak_rss_mb();
    const tl::SolidCut cut{{0.1, 0, 0}, {1, 0.5, 2}};
    const auto t0 = std::chrono::steady_clock::now();
    const tl::VtkDataset section = tl::cut_solid(solid, cut, "bench");
    const double cut_s = seconds_since(t0);
    const auto t1 = std::chrono::steady_clock::now();
    const tl::TensorField2 field = tl::to_tensor_field(section, "bench");
    const double field_s = seconds_since(t1);
    std::printf("%-10zu %10.3f %10.3f %10zu %12.1f %12.1f\n", solid.solids.size(), cut_s, field_s,
                field.mesh.triangles.size(), before, peak_rss_mb());
  }
  return 0;
}
