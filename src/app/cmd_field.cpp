// tensorloom field — writes a built-in stress field, or a field file as tensorloom reads it (a
// solid's cut, a time step, joined components), as .vtu.
//   tensorloom field --load two-point --plane z=0.5 --resolution 257 -o two-point.vtu
//   tensorloom field solid.vtu --cut origin=0,0,0,normal=1,0,2 -o cut.vtu
// A file's field is written with its points in the world, on its plane (vtu_writer.h), so the
// cut lies over the solid in ParaView; a built-in field keeps its 2-D coordinates.
#include <fmt/core.h>
#include <chrono>
#include <memory>

#include "app/commands.h"
#include "app/field_options.h"
#include "field/field_summary.h"
#include "pipeline/write_outputs.h"
#include "sources/vtu_writer.h"

namespace tl {

void register_field_command(CLI::App& app) {
  struct State {
    BuiltinField field;
    std::string input;
    ReadOptions read;
    std::string output;
    bool quiet = false;
  };
  auto state = std::make_shared<State>();
  CLI::App* cmd = app.add_subcommand(
      "field",
      "Make a built-in stress field (Boussinesq point loads on a cube, cut by a plane), or write "
      "a field file as tensorloom reads it (e.g. a solid's --cut) as .vtu");
  cmd->add_option("file", state->input,
                  "A field file to write as read (.vtk, .vtu, .vtp, .pvtu, .pvd, .xdmf, .exo); "
                  "without it, the built-in field");
  add_field_options(*cmd, state->field);
  add_read_options(*cmd, state->read);
  cmd->add_option("-o,--output", state->output, "Output .vtu file")->required();
  cmd->add_flag("-q,--quiet", state->quiet, "Print nothing on success");
  cmd->callback([state, cmd] {
    check_field_source_options(*cmd, state->input);
    check_output_places({state->output});  // before a large field is made
    const auto start = std::chrono::steady_clock::now();
    const bool from_file = !state->input.empty();
    const TensorField2 field =
        from_file ? read_tensor_field(state->input, state->read) : make_builtin_field(state->field);
    VtuWriteOptions write;
    write.world_points = from_file;
    write_vtu(field, state->output, write);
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
