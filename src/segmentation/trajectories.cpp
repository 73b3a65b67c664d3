#include "segmentation/trajectories.h"

#include <fmt/core.h>

#include <algorithm>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/file_names.h"
#include "field/field_scale.h"
#include "sources/vtu_builder.h"

namespace tl {

bool parse_trajectory_fields(const std::string& text, std::vector<EigenField>& out) {
  if (text == "major") return out = {EigenField::kMajor}, true;
  if (text == "minor") return out = {EigenField::kMinor}, true;
  if (text == "both") return out = {EigenField::kMajor, EigenField::kMinor}, true;
  return false;
}

Trajectories trace_trajectories(const TensorField2& input, const Segmentation& seg,
                                const TrajectoryParams& params, const PointLocator* locator) {
  // The tracer's thresholds (τ_R with Â) are the segmentation's: the field in its own scale
  // (the same mesh, so the same locator).
  const ScaledField scaled = scaled_field(input, seg.scale);
  const MeshTensorSource source =
      locator ? MeshTensorSource(scaled.field, *locator) : MeshTensorSource(scaled.field);
  TensorlineParams tracer = seg.tensorline;
  tracer.relative_shear_constant = scaled.relative_shear_constant;
  const Box2 domain = bounding_box(input.mesh.points);
  Trajectories t;
  t.separation = params.separation * domain.longer_side();
  EvenTensorlineParams even;
  even.separation = t.separation;
  even.test_ratio = params.test_ratio;
  for (EigenField f : params.fields) {
    std::vector<Tensorline> lines =
        evenly_spaced_tensorlines(source, seg.degenerate.points, tracer, f, domain, even);
    t.lines.insert(t.lines.end(), std::make_move_iterator(lines.begin()),
                   std::make_move_iterator(lines.end()));
  }
  return t;
}

namespace {

void write_vtp(const Trajectories& t, const std::string& path) {
  VtuBuilder b;
  std::vector<double> field, id;
  for (std::size_t i = 0; i < t.lines.size(); ++i) {
    std::vector<int64_t> ids;
    for (const Vec2& p : t.lines[i].points) {
      ids.push_back(static_cast<int64_t>(b.points.size() / 3));
      b.points.insert(b.points.end(), {p.x, p.y, 0.0});
    }
    b.add_cell(VtuBuilder::kPolyLine, ids);
    field.push_back(t.lines[i].field == EigenField::kMajor ? 0 : 1);
    id.push_back(static_cast<double>(i));
  }
  b.cell_array("field", 1, field);
  b.cell_array("id", 1, id);
  b.write_poly_lines(path, "tensorloom principal stress trajectories (field: 0 major, 1 minor)");
}

void write_csv(const Trajectories& t, const std::string& path) {
  write_file_atomically(path, [&](std::ostream& out) {
    out << "line,field,point,x,y\n";
    for (std::size_t i = 0; i < t.lines.size(); ++i)
      for (std::size_t k = 0; k < t.lines[i].points.size(); ++k)
        out << fmt::format("{},{},{},{:.17g},{:.17g}\n", i, to_string(t.lines[i].field), k,
                           t.lines[i].points[k].x, t.lines[i].points[k].y);
  });
}

}  // namespace

void check_trajectory_file_name(const std::string& path) {
  const std::string ending = lowercase_extension(path);
  if (ending != ".vtp" && ending != ".csv")
    throw InputError(path, "", "trajectories are written as .vtp or .csv, not '" + ending + "'",
                     "name the file out.vtp (ParaView) or out.csv");
}

void write_trajectories(const Trajectories& t, const std::string& path) {
  check_trajectory_file_name(path);
  if (lowercase_extension(path) == ".vtp")
    write_vtp(t, path);
  else
    write_csv(t, path);
}

}  // namespace tl
