// tensorloom info — what a field file holds, or the field of a scene (after its cut).
//   tensorloom info field.vtu [--json] [--array NAME] [--components xx,yy,xy] [--time T]
//   tensorloom info scene.json [--json]       (the scene's "field" block: its file or built-in)
//   tensorloom info image.exr [--json]        (how a render was made: pipeline/provenance.h)
#include <fmt/core.h>

#include <algorithm>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "app/commands.h"
#include "app/field_options.h"
#include "core/error.h"
#include "core/json_reader.h"
#include "core/output_kinds.h"
#include "field/field_scale.h"
#include "field/field_summary.h"
#include "output/exr_reader.h"
#include "pipeline/prepared_scene.h"
#include "scene/scene_file.h"
#include "sources/read_field.h"

namespace tl {
namespace {

// The field `info` describes: a field file as the read options say, or a scene's field (its
// file read as its "field" block says, or its built-in field) with the scene's scale and unit
// where the command line gives none.
TensorField2 info_field(const std::string& input, const ReadOptions& read, const CLI::App& cmd,
                        FieldScaleParams& params) {
  if (!looks_like_scene_file(input)) return read_tensor_field(input, read);
  for (const char* option : {"--array", "--components", "--cut", "--time"})
    if (cmd.count(option) > 0)
      throw InputError(input, option, "a scene's field is read as the scene says",
                       "set it in the scene's \"field\" block, or with --set on render");
  const SceneDesc scene = load_scene_file(input);
  TensorField2 field = load_scene_field(scene.field);
  if (!params.lambda_ref) params.lambda_ref = scene.field.scale.lambda_ref;
  if (!params.relative_shear_constant)
    params.relative_shear_constant = scene.field.scale.relative_shear_constant;
  if (!scene.field.unit.empty()) field.unit = scene.field.unit;  // as render takes it
  return field;
}

// What an EXR tensorloom wrote records of its making (pipeline/provenance.h), and what has
// changed since (an input, the build).
void print_image_info(const std::string& image, bool json) {
  const ExrHeader h = ExrReader(image).header();
  const RecordedRender r = recorded_render(image, h.provenance, this_build());
  const nlohmann::json p = parse_json_text(h.provenance, image);
  if (json) {
    nlohmann::json j = p;
    j["file"] = image;
    j["image"] = {{"width", h.width},
                  {"height", h.height},
                  {"window", {h.window.x0, h.window.y0, h.window.x1, h.window.y1}},
                  {"spp", h.samples_per_pixel},
                  {"seed", h.seed}};
    j["changes"] = r.changes;
    fmt::print("{}\n", j.dump(2));
    return;
  }
  const nlohmann::json& b = p.at("tensorloom");
  fmt::print("{}\n  made by    tensorloom {} (revision {}, instruction set {})\n", image,
             b.at("version").get<std::string>(), b.at("revision").get<std::string>(),
             b.at("isa").get<std::string>());
  fmt::print("  scene      {} (hash {})\n", p.at("scene").at("path").get<std::string>(),
             p.at("scene").at("hash").get<std::string>());
  fmt::print("  image      {}x{}, window [{},{},{},{}], {} spp, seed {}\n", h.width, h.height,
             h.window.x0, h.window.y0, h.window.x1, h.window.y1, h.samples_per_pixel, h.seed);
  fmt::print("  field      digest {}\n", p.at("field").at("digest").get<std::string>());
  for (const nlohmann::json& in : p.at("inputs"))
    fmt::print("  input      {} ({} bytes, FNV-1a {})\n", in.at("file").get<std::string>(),
               in.at("bytes").dump(), in.at("fnv1a").get<std::string>());
  fmt::print("  cache      segmentation {}\n", p.at("cache").at("segmentation").get<std::string>());
  for (const std::string& c : r.changes) fmt::print("  changed    {}\n", c);
  fmt::print("  again      tensorloom render --from {} -o NEW.exr{}\n", image,
             r.changes.empty() ? " (the same bits expected)" : " (the bits may differ)");
}

}  // namespace

void register_info_command(CLI::App& app) {
  struct State {
    std::string input;
    bool json = false;
    ReadOptions read;
    FieldScaleParams scale;
  };
  auto state = std::make_shared<State>();
  CLI::App* cmd = app.add_subcommand(
      "info", "Print vertex and triangle counts, bounds and eigenvalue ranges of a field file");
  cmd->add_option("file", state->input,
                  "A field file (.vtk, .vtu, .vtp, .pvtu, .pvd, .xdmf, .exo), a scene (.json), or "
                  "an EXR tensorloom rendered (how it was made)")
      ->required();
  cmd->add_flag("--json", state->json, "Print JSON instead of text");
  add_read_options(*cmd, state->read);
  cmd->add_option("--max-input-bytes", state->read.max_input_bytes, "Refuse larger input files")
      ->capture_default_str();
  add_field_scale_options(*cmd, state->scale);
  cmd->callback([state, cmd] {
    if (output_kind(state->input) == OutputKind::kExr)
      return print_image_info(state->input, state->json);
    FieldScaleParams params = state->scale;
    const TensorField2 field = info_field(state->input, state->read, *cmd, params);
    // The scale render draws this field at (resolve_field_scale, the one function both use), so
    // that τ_R here is the τ_R of the EXR; a field zero everywhere has none (render refuses it).
    const bool zero = std::all_of(field.tensors.begin(), field.tensors.end(),
                                  [](const SymTensor2& t) { return t == SymTensor2{}; });
    const std::optional<FieldScale> scale =
        zero && !params.lambda_ref
            ? std::nullopt
            : std::optional<FieldScale>(resolve_field_scale(field, params, "info"));
    const FieldSummary s = summarize(field, scale ? scale->relative_shear_constant : 1.0);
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
          {"lambda_ref", scale ? nlohmann::json(scale->lambda_ref) : nlohmann::json()},
          {"relative_shear_constant",
           scale ? nlohmann::json(scale->relative_shear_constant) : nlohmann::json()},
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
    if (scale) {
      fmt::print("  scale      {}\n", describe_field_scale(*scale, field.unit));
      fmt::print("  tauR       [{:.4g}, {:.4g}] (with that A, as render computes it)\n",
                 s.tau_r.min, s.tau_r.max);
    } else {
      fmt::print("  scale      none: the field is zero everywhere (render refuses it)\n");
    }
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
