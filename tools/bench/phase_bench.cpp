// phase_bench — what the global stripe phase (src/phase) costs and how well it follows the field.
//
//   build/tools/bench/phase_bench [film=1024] [resolution ...]     (default: 129 257 513 1025)
//
// For the two-point load cut at z = 0.5 (the default scene's field) at each resolution: the
// subdivision k of the field's triangles the phase is solved on and the solve time of the major
// and of the minor phase (seconds, one after the other, for the period and the cut the renderer
// uses for 8 px stripes on a `film` px film, phase_setup.h), the peak resident memory of the
// process so far (MB), and the alignment of each phase on a 512² grid of points over the domain
// (the pixel centres of a 512-pixel image of it): the share of anisotropic points whose iso-phase
// line is within 10° of the field's eigenvector, and the median and 95th percentile angle. Then the
// same alignment for the one-point load. A plain program, not a test: figures are for reading, not
// asserting.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "common/bench_args.h"
#include "common/process_stats.h"
#include "field/geometry2.h"
#include "phase/phase_alignment.h"
#include "phase/phase_setup.h"
#include "phase/stripe_phase.h"
#include "sources/plane_cut.h"

namespace {

using tl::peak_rss_mb;
using tl::seconds_since;

void report(const char* name, int n, const tl::TensorField2& f, int film) {
  // The renderer's base period and cut for 8 px stripes across the film.
  double seconds[2];
  tl::StripePhase phase[2];
  int cut = 1;
  for (int k = 0; k < 2; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    const tl::PhaseSetup setup =
        tl::phase_setup(f, k == 0 ? tl::EigenField::kMajor : tl::EigenField::kMinor,
                        8 * tl::bounding_box(f.mesh.points).longer_side() / film, std::nullopt);
    phase[k] = tl::solve_stripe_phase(f, setup.params);
    cut = setup.params.subdivision;
    seconds[k] = seconds_since(t0);
  }
  const double rss = peak_rss_mb();
  const tl::AlignmentStats major = tl::measure_phase_alignment(f, phase[0], 512);
  const tl::AlignmentStats minor = tl::measure_phase_alignment(f, phase[1], 512);
  std::printf("%-10s %-7s %3d %8.2f %8.2f %9.0f   %6.1f%% %6.2f %6.2f   %6.1f%% %6.2f %6.2f  %zu\n",
              name, (std::to_string(n) + "^2").c_str(), cut, seconds[0], seconds[1], rss,
              100 * major.within_10deg, major.median_deg, major.p95_deg, 100 * minor.within_10deg,
              minor.median_deg, minor.p95_deg, major.samples);
}

}  // namespace

int main(int argc, char** argv) {
  const tl::BenchArgs args(argc, argv, "phase_bench [film=1024] [resolution ...]",
                           "global stripe phase: solve time, memory and alignment per resolution");
  int first = 1, film = 1024;
  if (argc > 1 && std::string(argv[1]).rfind("film=", 0) == 0) {
    film = std::atoi(argv[1] + 5);
    if (film < 16 || film > 65536) {
      std::fprintf(stderr, "phase_bench: film=%s: expected 16 to 65536 pixels\n", argv[1] + 5);
      return 2;
    }
    first = 2;
  }
  std::vector<int> sizes;
  for (int i = first; i < argc; ++i) sizes.push_back(args.integer(i, 0, 9, 4097));
  if (sizes.empty()) sizes = {129, 257, 513, 1025};
  std::printf("film %d px\n%-10s %-7s %3s %8s %8s %9s   %-21s   %-21s  %s\n", film, "load", "grid",
              "k", "major s", "minor s", "peak MB", "major: <10deg med p95",
              "minor: <10deg med p95", "points");
  for (const bool two : {true, false}) {
    const tl::CubeLoadCase loads = two ? tl::two_point_load() : tl::one_point_load();
    const tl::PlaneCut plane = tl::parse_axis_plane("z=0.5", loads.half_size);
    for (int n : sizes)
      report(two ? "two-point" : "one-point", n, tl::sample_plane_cut(loads, plane, n, n), film);
  }
  return 0;
}
