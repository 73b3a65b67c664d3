// phase_bench — what the global stripe phase (src/phase) costs and how well it follows the field.
//
//   build/tools/bench/phase_bench [resolution ...]     (default: 129 257 513 1025)
//
// For the two-point load cut at z = 0.5 (the default scene's field) at each resolution: the
// solve time of the major and of the minor phase (seconds, one after the other, for the period
// the renderer uses for 8 px stripes on a 1024 px film), the peak resident memory of the process so
// far (MB), and the alignment of each phase on a 512² grid of points over the domain (the pixel
// centres of a 512-pixel image of it): the share of anisotropic points whose iso-phase line is
// within 10° of the field's eigenvector, and the median and 95th percentile angle. Then the same
// alignment for the one-point load. A plain program, not a test: figures are for reading, not
// asserting.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "common/bench_args.h"
#include "common/process_stats.h"
#include "field/geometry2.h"
#include "phase/phase_alignment.h"
#include "phase/stripe_phase.h"
#include "sources/plane_cut.h"

namespace {

using tl::peak_rss_mb;
using tl::seconds_since;

void report(const char* name, int n, const tl::TensorField2& f) {
  // The renderer's base period for the default scene (8 px stripes across a 1024 px film),
  // no finer than the mesh carries.
  const double period =
      tl::stripe_phase_period(f.mesh, 8 * tl::bounding_box(f.mesh.points).longer_side() / 1024);
  double seconds[2];
  tl::StripePhase phase[2];
  for (int k = 0; k < 2; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    phase[k] = tl::solve_stripe_phase(
        f, {k == 0 ? tl::EigenField::kMajor : tl::EigenField::kMinor, period});
    seconds[k] = seconds_since(t0);
  }
  const double rss = peak_rss_mb();
  const tl::AlignmentStats major = tl::measure_phase_alignment(f, phase[0], 512);
  const tl::AlignmentStats minor = tl::measure_phase_alignment(f, phase[1], 512);
  std::printf("%-10s %-7s %8.2f %8.2f %9.0f   %6.1f%% %6.2f %6.2f   %6.1f%% %6.2f %6.2f  %zu\n",
              name, (std::to_string(n) + "^2").c_str(), seconds[0], seconds[1], rss,
              100 * major.within_10deg, major.median_deg, major.p95_deg, 100 * minor.within_10deg,
              minor.median_deg, minor.p95_deg, major.samples);
}

}  // namespace

int main(int argc, char** argv) {
  const tl::BenchArgs args(argc, argv, "phase_bench [resolution ...]",
                           "global stripe phase: solve time, memory and alignment per resolution");
  std::vector<int> sizes;
  for (int i = 1; i < argc; ++i) sizes.push_back(args.integer(i, 0, 9, 4097));
  if (sizes.empty()) sizes = {129, 257, 513, 1025};
  std::printf("%-10s %-7s %8s %8s %9s   %-21s   %-21s  %s\n", "load", "grid", "major s", "minor s",
              "peak MB", "major: <10deg med p95", "minor: <10deg med p95", "points");
  for (const bool two : {true, false}) {
    const tl::CubeLoadCase loads = two ? tl::two_point_load() : tl::one_point_load();
    const tl::PlaneCut plane = tl::parse_axis_plane("z=0.5", loads.half_size);
    for (int n : sizes)
      report(two ? "two-point" : "one-point", n, tl::sample_plane_cut(loads, plane, n, n));
  }
  return 0;
}
