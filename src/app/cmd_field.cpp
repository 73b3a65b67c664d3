// tensorloom field — writes a built-in stress field as .vtu.
//   tensorloom field --load two-point --plane z=0.5 --resolution 257 -o two-point.vtu
#include <fmt/core.h>
#include <chrono>
#include <memory>

#include "app/commands.h"
#include "app/field_options.h"
#include "field/field_summary.h"
#include "sources/vtu_writer.h"

namespace tl {

void register_field_command(CLI::App& app) {
  struct State {
    BuiltinField field;
    std::string output;
    bool quiet = false;
  };
  auto state = std::make_shared<State>();
  CLI::App* cmd = app.add_subcommand(
      "field", "Make a built-in stress field (Boussinesq point loads on a cube, cut by a plane)");
  add_field_options(*cmd, state->field);
  cmd->add_option("-o,--output", state->output, "Output .vtu file")->required();
  cmd->add_flag("-q,--quiet", state->quiet, "Print nothing on success");
  cmd->callback([state] {
    const auto start = std::chrono::steady_clock::now();
    const TensorField2 field = make_builtin_field(state->field);
    write_vtu(field, state->output);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (state->quiet) return;
    const FieldSummary s = summarize(field);
    fmt::print("{}: {} vertices, {} triangles, {} ({:.2f} s)\n", state->output, s.vertices,
               s.triangles, field.origin, seconds);
    fmt::print("  lambda1 [{:.6g}, {:.6g}]  lambda2 [{:.6g}, {:.6g}]  tauR [{:.4g}, {:.4g}]\n",
               s.lambda1.min, s.lambda1.max, s.lambda2.min, s.lambda2.max, s.tau_r.min,
               s.tau_r.max);
  });
}

}  // namespace tl
