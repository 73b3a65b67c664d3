// stripe_report — issue 33's measures of a stripe figure, on a render's EXR (its colour and its
// cell and glyph ids): the share of domain pixels farther than 0.6 periods from a fully dark
// pixel (ghost stripes, common/stripe_measures.h) and the dark stripes along the middle row.
// A plain program that prints figures, not a test.
//
//   tensorloom render scenes/fig4a-major-even.json --size 1448x1448 -o a.exr
//   build/tools/bench/stripe_report a.exr 8        # 8: the figure's period_px
#include <fmt/core.h>

#include <cstdlib>
#include <exception>

#include "common/bench_args.h"
#include "common/stripe_measures.h"
#include "output/exr_reader.h"

int main(int argc, char** argv) {
  using namespace tl;
  const char* usage = "stripe_report image.exr period_px";
  const BenchArgs args(argc, argv, usage,
                       "ghost stripes (far from a fully dark pixel) and middle-row stripes");
  if (argc != 3) {
    std::fprintf(stderr, "usage: %s\n", usage);
    return 2;
  }
  try {
    ExrReader reader(argv[1]);
    FilmBand film{reader.header().window, {}};
    reader.read_band(film);
    const double period = std::atof(argv[2]);
    if (!(period > 0)) throw std::runtime_error("period_px must be positive");
    const StripeMeasures m = measure_stripes(film, period);
    fmt::print("{}: {}x{}, {} domain pixels\n", argv[1], film.rect.width(), film.rect.height(),
               m.domain_pixels);
    fmt::print("  farther than 0.6 periods ({:.3g} px) from a fully dark pixel: {:.3f} %\n",
               0.6 * period, 100 * m.ghost_share);
    fmt::print("  dark stripes along the middle row: {}\n", m.middle_row_stripes);
    fmt::print("  whole periods of phase.major along 9 rows: {}\n", m.row_phase_periods);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "stripe_report: %s\n", e.what());
    return 1;
  }
  return 0;
}
