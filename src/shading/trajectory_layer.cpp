#include "shading/trajectory_layer.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"
#include "field/geometry2.h"
#include "segmentation/trajectories.h"
#include "topology/eigen_field.h"

namespace tl {
namespace {

// How a segment is drawn; a run of a line ends where this changes.
struct SegmentStyle {
  bool compression = false;
  double width_factor = 1;
  int level = -1;  // colour by a scalar: its map position in 1/64 steps
  bool operator==(const SegmentStyle&) const = default;
};

constexpr int kColorLevels = 64;

SegmentStyle style_at(const TrajectoryLayer& layer, const TensorSource& source, EigenField field,
                      Vec2 a, Vec2 b, const FieldScale& scale, SegmentStyle previous) {
  const double lambda_ref = scale.lambda_ref;
  const std::optional<SymTensor2> t = source.sample(0.5 * (a + b));
  if (!t) return previous;  // a midpoint on the boundary's far side of a concave corner
  const Eigen2 e = eigen_decompose(*t);
  const double sigma = field == EigenField::kMajor ? e.lambda1 : e.lambda2;
  SegmentStyle s;
  s.compression = (layer.color_by_sign || layer.dashed_compression) && sigma < 0;
  if (layer.width_by_stress)
    s.width_factor = std::clamp(std::round(4 * std::abs(sigma) / lambda_ref) / 4, 0.25, 2.0);
  if (const auto& c = layer.color.by_scalar) {
    const double v =
        scalar_value(c->scalar, e, compute_invariants(e, scale.relative_shear_constant));
    const double x = c->hi > c->lo ? std::clamp((v - c->lo) / (c->hi - c->lo), 0.0, 1.0) : 0.5;
    s.level = static_cast<int>(std::lround(x * (kColorLevels - 1)));
  }
  return s;
}

// One trajectory cut into runs of one style.
void add_runs(const TrajectoryLayer& layer, const Tensorline& line, uint32_t index,
              const TensorSource& source, const FieldScale& scale, std::vector<ArtRun>& runs) {
  SegmentStyle current;
  bool open = false;
  for (std::size_t k = 0; k + 1 < line.points.size(); ++k) {
    const SegmentStyle s =
        style_at(layer, source, line.field, line.points[k], line.points[k + 1], scale, current);
    if (!open || !(s == current)) {
      ArtRun run;
      run.points = {line.points[k]};
      run.line = index;
      run.group = trajectory_group(line.field, s.compression);
      run.color = layer.color_by_sign
                      ? (s.compression ? layer.compression_color : layer.tension_color)
                  : line.field == EigenField::kMajor ? layer.major_color
                                                     : layer.minor_color;
      if (s.level >= 0)
        run.color =
            evaluate(layer.color.by_scalar->map, static_cast<double>(s.level) / (kColorLevels - 1));
      run.width_px = layer.line_width_px * s.width_factor;
      run.dashed = layer.dashed_compression && s.compression;
      runs.push_back(std::move(run));
      current = s, open = true;
    }
    runs.back().points.push_back(line.points[k + 1]);
  }
}

}  // namespace

int trajectory_group(EigenField field, bool compression) {
  return (field == EigenField::kMajor ? 0 : 2) + (compression ? 1 : 0);
}
EigenField group_field(int group) {
  return group < 2 ? EigenField::kMajor : EigenField::kMinor;
}
bool group_compression(int group) {
  return group % 2 == 1;
}

std::shared_ptr<const TrajectoryGeometry> prepare_trajectories(const TrajectoryLayer& layer,
                                                               const TensorField2& field,
                                                               const PointLocator& locator,
                                                               const Segmentation& seg,
                                                               double domain_px) {
  TrajectoryParams params;
  params.fields = layer.fields;
  params.test_ratio = layer.test_ratio;
  params.separation = layer.separation;
  if (layer.separation_mm > 0 && domain_px > 0)
    params.separation = std::clamp(layer.separation_mm / 25.4 * layer.dpi / domain_px, 2.5e-4, 0.5);
  const Trajectories t = trace_trajectories(field, seg, params, &locator);
  auto g = std::make_shared<TrajectoryGeometry>();
  g->separation = t.separation;
  g->art.dash_px = layer.dash_px;
  const MeshTensorSource source(field, locator);
  for (uint32_t i = 0; i < t.lines.size(); ++i)
    add_runs(layer, t.lines[i], i, source, seg.scale, g->art.runs);
  index_line_art(g->art, bounding_box(field.mesh.points));
  return g;
}

Rgba shade(const TrajectoryLayer&, const TrajectoryGeometry* lines, const ShadingPoint& p) {
  return lines ? shade_line_art(lines->art, p.position, p.pixel_world) : Rgba{};
}

void read_params(JsonReader& r, TrajectoryLayer& t, const LayerReadContext& context) {
  std::string direction = "both";
  r.string("direction", direction, {"major", "minor", "both"});
  parse_trajectory_fields(direction, t.fields);
  r.number("separation", t.separation, 2.5e-4, 0.5);
  r.number("separation_mm", t.separation_mm, 0, 1e4, true);
  if (t.separation_mm > 0 && r.has("separation"))
    throw InputError("", r.path() + ".separation_mm", "give separation or separation_mm, not both",
                     "");
  t.dpi = context.dpi;
  r.number("test_ratio", t.test_ratio, 0.1, 1);
  r.number("line_width_px", t.line_width_px, 0, 1000, true);
  t.major_color = read_rgb(r, "major_color", t.major_color);
  t.minor_color = read_rgb(r, "minor_color", t.minor_color);
  std::string color_by = "field", width_by = "none";
  r.string("color_by", color_by, {"field", "sign"});
  t.color_by_sign = color_by == "sign";
  read_pattern_color(r, "color", t.color);
  if (r.has("color") && !t.color.by_scalar) t.major_color = t.minor_color = t.color.rgb;
  if (t.color.by_scalar && t.color_by_sign)
    throw InputError("", r.path() + ".color", "colours the lines by a scalar, and color_by by sign",
                     "give one of them");
  t.tension_color = read_rgb(r, "tension_color", t.tension_color);
  t.compression_color = read_rgb(r, "compression_color", t.compression_color);
  r.string("width_by", width_by, {"none", "stress"});
  t.width_by_stress = width_by == "stress";
  r.boolean("dashed_compression", t.dashed_compression);
  r.number("dash_px", t.dash_px, 0.5, 1000);
}

}  // namespace tl
