// tensorloom compare A.exr B.exr — two renders compared channel by channel
// (output/exr_compare.h): a table, or --json; exit 0 the same, 1 different, 2 cannot compare.
//   tensorloom compare new.exr reference.exr [--tolerance tauR=1e-6 ...] [--json] [--diff d.png]
#include <fmt/core.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "core/error.h"
#include "output/difference_png.h"
#include "output/exr_compare.h"
#include "pipeline/write_outputs.h"

namespace tl {
namespace {

ComparisonSettings settings_from(const std::vector<std::string>& tolerances,
                                 double colour_tolerance, double colour_fraction) {
  ComparisonSettings s;
  s.colour_tolerance = colour_tolerance, s.colour_fraction = colour_fraction;
  for (const std::string& t : tolerances) {
    const std::size_t eq = t.find('=');
    char* end = nullptr;
    const double v = eq == std::string::npos ? NAN : std::strtod(t.c_str() + eq + 1, &end);
    if (eq == std::string::npos || eq == 0 || !end || *end != '\0' || !(v >= 0))
      throw InputError("", "--tolerance '" + t + "'", "expected CHANNEL=VALUE, VALUE >= 0",
                       "e.g. --tolerance tauR=1e-6");
    s.tolerance[t.substr(0, eq)] = v;
  }
  return s;
}

nlohmann::json as_json(const Comparison& c) {
  nlohmann::json j;
  j["same"] = c.same();
  if (c.flip.computed) j["flip"] = {{"mean", c.flip.mean}, {"max", c.flip.max}};
  for (const ChannelDifference& d : c.channels)
    j["channels"][d.name] = {{"max_abs", std::isfinite(d.max_abs) ? d.max_abs : -1},
                             {"mean_abs", d.mean_abs()},
                             {"rms", d.rms()},
                             {"over", d.over},
                             {"pixels", d.pixels},
                             {"tolerance", d.tolerance},
                             {"passes", d.passes},
                             {"integer", d.integer}};
  return j;
}

void print_table(const Comparison& c) {
  fmt::print("{:<12} {:>12} {:>12} {:>12} {:>10}  {}\n", "channel", "max |d|", "mean |d|", "rms",
             "over", "");
  for (const ChannelDifference& d : c.channels) {
    const std::string over = d.integer ? fmt::format("{} ids", d.over)
                                       : fmt::format("{:.3g} %", 100 * d.fraction_over());
    fmt::print("{:<12} {:>12.4g} {:>12.4g} {:>12.4g} {:>10}  {}\n", d.name, d.max_abs, d.mean_abs(),
               d.rms(), over, d.passes ? "" : "DIFFERS");
  }
  if (c.flip.computed)
    fmt::print("FLIP (perceptual, the colour at 67 pixels per degree): mean {:.4g}, max {:.4g}\n",
               c.flip.mean, c.flip.max);
  std::size_t differ = 0;
  for (const ChannelDifference& d : c.channels) differ += !d.passes;
  if (differ == 0)
    fmt::print("same (within the tolerances)\n");
  else
    fmt::print("different: {} channels\n", differ);
}

}  // namespace

void register_compare_command(CLI::App& app) {
  struct State {
    std::string a, b;
    std::vector<std::string> tolerances;
    double colour_tolerance = 0.016, colour_fraction = 0.01;
    bool json = false;
    std::string diff;
  };
  auto st = std::make_shared<State>();
  CLI::App* cmd = app.add_subcommand(
      "compare", "Compare two renders channel by channel (exit 0 same, 1 different, 2 cannot)");
  cmd->add_option("a", st->a, "An EXR tensorloom wrote")->required();
  cmd->add_option("b", st->b, "The EXR to compare it with (the reference)")->required();
  cmd->add_option("--tolerance", st->tolerances,
                  "CHANNEL=VALUE: an absolute per-pixel tolerance (data channels are exact "
                  "otherwise)");
  cmd->add_option("--colour-tolerance", st->colour_tolerance, "Per pixel and colour channel")
      ->capture_default_str();
  cmd->add_option("--colour-fraction", st->colour_fraction,
                  "Of the pixels that may exceed the colour tolerance")
      ->capture_default_str();
  cmd->add_flag("--json", st->json, "Print the numbers as JSON");
  cmd->add_option("--diff", st->diff,
                  "Write a picture of the differences (.png: black same, blue within the colour "
                  "tolerance, red to yellow beyond it, magenta a data channel only)");
  cmd->callback([st] {
    ComparisonSettings settings =
        settings_from(st->tolerances, st->colour_tolerance, st->colour_fraction);
    settings.difference_map = !st->diff.empty();
    if (!st->diff.empty()) {
      if (std::filesystem::path(st->diff).extension() != ".png")
        throw InputError(st->diff, "--diff", "the picture of the differences is a PNG",
                         "name it NAME.png");
      check_output_places({st->diff});  // before the comparison: no work lost to a bad place
    }
    const Comparison c = compare_exrs(st->a, st->b, settings);
    if (!st->diff.empty()) write_difference_png(c.map, st->diff);
    if (st->json)
      std::cout << as_json(c).dump(1) << "\n";
    else
      print_table(c);
    if (!c.same()) throw CommandExit(1);
  });
}

}  // namespace tl
