// segment_bench — segmentation time and peak memory of the two-point load (z = 0.5 cut).
//
//   build/tools/bench/segment_bench [resolution ...]      (default: 129 257 513)
//
// Each resolution runs in a child process so that its peak resident memory is its own.
// Prints the field generation time, the segmentation time split by stage, the cell-geometry
// stage (resampling, triangulation, (s,t), barycentroids), the cell counts, and the peak RSS
// of the segmentation alone and with the cell stage; under each row the segmentation + cell
// seconds and their ratio to the previous row's (issue 14's goal: 513² → 1025² at most 5x for
// 4x the triangles). A plain program: figures for reading.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "cells/cell_geometry.h"
#include "segmentation/segmentation.h"
#include "sources/plane_cut.h"

namespace {

double peak_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;
}

// Runs one resolution; returns the segmentation + cell stage seconds.
double run(int n) {
  const auto t0 = std::chrono::steady_clock::now();
  const tl::TensorField2 f =
      tl::sample_plane_cut(tl::two_point_load(), tl::parse_axis_plane("z=0.5", 1.0), n, n);
  const double gen = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const tl::Segmentation s = tl::segment_field(f);
  const double seg_peak = peak_mb();
  const tl::CellGeometry g = tl::build_cell_geometry(f, s);
  int quads = 0;
  for (const auto& c : s.cells) quads += c.cls == tl::CellClass::kQuad;
  std::printf("%-7s %10zu %8.3f %8.3f %8.3f %8.3f %8.3f %7zu %7d %9.1f %8.3f %9zu",
              (std::to_string(n) + "^2").c_str(), f.mesh.triangles.size(), gen,
              s.stats.seconds_topology, s.stats.seconds_arrangement, s.stats.seconds_refine,
              s.stats.seconds_total, s.cells.size(), quads, seg_peak, g.stats.seconds,
              g.stats.triangles);
  std::fflush(stdout);
  return s.stats.seconds_total + g.stats.seconds;
}

}  // namespace

int usage(const char* self, int status) {
  std::fprintf(status ? stderr : stdout,
               "usage: %s [resolution ...]   grid vertices per side, 2 to 16385 (default: 129 257 "
               "513)\n",
               self);
  return status;
}

int main(int argc, char** argv) {
  std::vector<int> sizes;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "-h" || a == "--help") return usage(argv[0], 0);
    char* end = nullptr;
    const long n = std::strtol(argv[i], &end, 10);
    if (end == argv[i] || *end != 0 || n < 2 || n > 16385) {
      std::fprintf(stderr, "segment_bench: not a resolution: '%s'\n", argv[i]);
      return usage(argv[0], 2);
    }
    sizes.push_back(static_cast<int>(n));
  }
  if (sizes.empty()) sizes = {129, 257, 513};
  std::printf("%-7s %10s %8s %8s %8s %8s %8s %7s %7s %9s %8s %9s %9s\n", "grid", "triangles",
              "field s", "topo s", "arr s", "refine s", "seg s", "cells", "quads", "seg MB",
              "cells s", "cell tris", "peak MB");
  std::printf("%-7s %10s %8s\n", "", "seg+cells s", "x prev");
  double previous = 0;
  for (int n : sizes) {
    std::fflush(stdout);
    int channel[2];
    if (pipe(channel) != 0) return 1;
    const pid_t child = fork();
    if (child == 0) {
      const double seconds = run(n);
      if (write(channel[1], &seconds, sizeof seconds) != sizeof seconds) std::_Exit(1);
      std::_Exit(0);
    }
    close(channel[1]);
    double seconds = 0;
    const bool got = read(channel[0], &seconds, sizeof seconds) == sizeof seconds;
    close(channel[0]);
    int status = 0;
    rusage usage{};
    wait4(child, &status, 0, &usage);
    std::printf(" %9.1f\n", static_cast<double>(usage.ru_maxrss) / 1024.0);
    if (!got) continue;
    // The growth from the previous resolution (4x the triangles when the side doubles).
    std::printf("%-7s %10.3f %8s\n", "", seconds,
                previous > 0 ? std::to_string(seconds / previous).substr(0, 5).c_str() : "-");
    previous = seconds;
  }
  return 0;
}
