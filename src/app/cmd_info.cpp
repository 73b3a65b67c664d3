// tensorloom info — what a field file holds.
//   tensorloom info field.vtu [--json] [--array NAME] [--components xx,yy,xy]
#include <fmt/core.h>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/commands.h"
#include "field/field_summary.h"
#include "sources/read_field.h"

namespace tl {

void register_info_command(CLI::App& app) {
  struct State {
    std::string input;
    bool json = false;
    ReadOptions read;
    double A = 1.0;
  };
  auto state = std::make_shared<State>();
  CLI::App* cmd = app.add_subcommand(
      "info", "Print vertex and triangle counts, bounds and eigenvalue ranges of a field file");
  cmd->add_option("file", state->input, "A .vtk or .vtu file")->required();
  cmd->add_flag("--json", state->json, "Print JSON instead of text");
  cmd->add_option("--array", state->read.tensor_array,
                  "Name of the tensor point array (default: the active tensors)");
  cmd->add_option("--components", state->read.components,
                  "Order of the tensor's components, e.g. xx,yy,zz,xy (default: by count)");
  cmd->add_option("--max-input-bytes", state->read.max_input_bytes, "Refuse larger input files")
      ->capture_default_str();
  cmd->add_option("--relative-shear-constant", state->A, "A of Eq. 1 for the tauR range")
      ->capture_default_str();
  cmd->callback([state] {
    const TensorField2 field = read_tensor_field(state->input, state->read);
    const FieldSummary s = summarize(field, state->A);
    if (state->json) {
      nlohmann::json j = {
          {"file", state->input},
          {"vertices", s.vertices},
          {"triangles", s.triangles},
          {"bounds", {{"x", {s.x.min, s.x.max}}, {"y", {s.y.min, s.y.max}}}},
          {"area", s.area},
          {"lambda1", {s.lambda1.min, s.lambda1.max}},
          {"lambda2", {s.lambda2.min, s.lambda2.max}},
          {"tauR", {s.tau_r.min, s.tau_r.max}},
          {"isotropic_vertices", s.isotropic_vertices},
          {"plane",
           {{"origin", {field.frame.origin.x, field.frame.origin.y, field.frame.origin.z}},
            {"e1", {field.frame.e1.x, field.frame.e1.y, field.frame.e1.z}},
            {"e2", {field.frame.e2.x, field.frame.e2.y, field.frame.e2.z}}}},
      };
      for (const FieldMetadata& m : field.metadata) j["metadata"][m.name] = m.values;
      j["notes"] = field.notes;
      if (!field.unit.empty()) j["unit"] = field.unit;
      fmt::print("{}\n", j.dump(2));
      return;
    }
    fmt::print("{}\n", state->input);
    fmt::print("  vertices   {}\n  triangles  {}\n", s.vertices, s.triangles);
    fmt::print("  bounds     x [{:.6g}, {:.6g}]  y [{:.6g}, {:.6g}]  area {:.6g}\n", s.x.min,
               s.x.max, s.y.min, s.y.max, s.area);
    fmt::print("  lambda1    [{:.6g}, {:.6g}]\n  lambda2    [{:.6g}, {:.6g}]\n", s.lambda1.min,
               s.lambda1.max, s.lambda2.min, s.lambda2.max);
    fmt::print("  tauR       [{:.4g}, {:.4g}] (A = {})\n", s.tau_r.min, s.tau_r.max, state->A);
    const PlaneFrame& f = field.frame;
    fmt::print(
        "  plane      origin ({:.6g}, {:.6g}, {:.6g})  e1 ({:.6g}, {:.6g}, {:.6g})  e2 ({:.6g}, "
        "{:.6g}, {:.6g})\n",
        f.origin.x, f.origin.y, f.origin.z, f.e1.x, f.e1.y, f.e1.z, f.e2.x, f.e2.y, f.e2.z);
    if (!field.unit.empty()) fmt::print("  unit       {}\n", field.unit);
    for (const std::string& note : field.notes) fmt::print("  note       {}\n", note);
  });
}

}  // namespace tl
