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
  bool operator==(const SegmentStyle&) const = default;
};

SegmentStyle style_at(const TrajectoryLayer& layer, const TensorSource& source, EigenField field,
                      Vec2 a, Vec2 b, double lambda_ref, SegmentStyle previous) {
  const std::optional<SymTensor2> t = source.sample(0.5 * (a + b));
  if (!t) return previous;  // a midpoint on the boundary's far side of a concave corner
  const Eigen2 e = eigen_decompose(*t);
  const double sigma = field == EigenField::kMajor ? e.lambda1 : e.lambda2;
  SegmentStyle s;
  s.compression = (layer.color_by_sign || layer.dashed_compression) && sigma < 0;
  if (layer.width_by_stress)
    s.width_factor = std::clamp(std::round(4 * std::abs(sigma) / lambda_ref) / 4, 0.25, 2.0);
  return s;
}

// One trajectory cut into runs of one style.
void add_runs(const TrajectoryLayer& layer, const Tensorline& line, uint32_t index,
              const TensorSource& source, double lambda_ref, std::vector<TrajectoryRun>& runs) {
  SegmentStyle current;
  bool open = false;
  for (std::size_t k = 0; k + 1 < line.points.size(); ++k) {
    const SegmentStyle s = style_at(layer, source, line.field, line.points[k], line.points[k + 1],
                                    lambda_ref, current);
    if (!open || !(s == current)) {
      TrajectoryRun run;
      run.points = {line.points[k]};
      run.field = line.field, run.line = index;
      run.compression = s.compression;
      run.color = layer.color_by_sign
                      ? (s.compression ? layer.compression_color : layer.tension_color)
                  : line.field == EigenField::kMajor ? layer.major_color
                                                     : layer.minor_color;
      run.width_px = layer.line_width_px * s.width_factor;
      run.dashed = layer.dashed_compression && s.compression;
      runs.push_back(std::move(run));
      current = s, open = true;
    }
    runs.back().points.push_back(line.points[k + 1]);
  }
}

void index_segments(TrajectoryGeometry& g, const Box2& domain) {
  for (uint32_t r = 0; r < g.runs.size(); ++r) {
    double start = 0;
    const std::vector<Vec2>& pts = g.runs[r].points;
    for (std::size_t k = 0; k + 1 < pts.size(); ++k) {
      g.segments.push_back({pts[k], pts[k + 1], r, start});
      start += length(pts[k + 1] - pts[k]);
    }
    g.widest_px = std::max(g.widest_px, g.runs[r].width_px);
  }
  g.grid =
      BinGrid::with_bin_size(domain.lo, domain.hi, std::max(domain.longer_side(), 1e-12) / 256);
  g.bins.resize(g.grid.size());
  for (uint32_t i = 0; i < g.segments.size(); ++i) {
    const auto& s = g.segments[i];
    g.grid.for_each_bin({std::min(s.a.x, s.b.x), std::min(s.a.y, s.b.y)},
                        {std::max(s.a.x, s.b.x), std::max(s.a.y, s.b.y)},
                        [&](std::size_t bin) { g.bins[bin].push_back(i); });
  }
}

// Distance from a point to a dashed run's "on" pieces (dash, gap, dash, …, from its start),
// given the perpendicular distance `across` and the arc position `along` of its closest point.
double dashed_distance(double across, double along, double dash) {
  const double phase = std::fmod(along, 2 * dash);
  if (phase <= dash) return across;
  return std::hypot(across, std::min(phase - dash, 2 * dash - phase));
}

}  // namespace

std::shared_ptr<const TrajectoryGeometry> prepare_trajectories(const TrajectoryLayer& layer,
                                                               const TensorField2& field,
                                                               const Segmentation& seg,
                                                               double domain_px) {
  TrajectoryParams params;
  params.fields = layer.fields;
  params.test_ratio = layer.test_ratio;
  params.separation = layer.separation;
  if (layer.separation_mm > 0 && domain_px > 0)
    params.separation = std::clamp(layer.separation_mm / 25.4 * layer.dpi / domain_px, 2.5e-4, 0.5);
  const Trajectories t = trace_trajectories(field, seg, params);
  auto g = std::make_shared<TrajectoryGeometry>();
  g->separation = t.separation;
  g->dash_px = layer.dash_px;
  const MeshTensorSource source(field);
  for (uint32_t i = 0; i < t.lines.size(); ++i)
    add_runs(layer, t.lines[i], i, source, seg.scale.lambda_ref, g->runs);
  index_segments(*g, bounding_box(field.mesh.points));
  return g;
}

Rgba shade(const TrajectoryLayer&, const TrajectoryGeometry* lines, const ShadingPoint& p) {
  if (!lines || !(p.pixel_world > 0)) return {};
  const TrajectoryGeometry& g = *lines;
  const double pixel = p.pixel_world;
  const double reach = (0.5 * g.widest_px + 1) * pixel;
  double best = 0;
  uint32_t best_run = 0;
  g.grid.for_each_bin({p.position.x - reach, p.position.y - reach},
                      {p.position.x + reach, p.position.y + reach}, [&](std::size_t bin) {
                        for (uint32_t i : g.bins[bin]) {
                          const auto& s = g.segments[i];
                          const TrajectoryRun& run = g.runs[s.run];
                          const Vec2 c = closest_point_on_segment(p.position, s.a, s.b);
                          double d = length(p.position - c);
                          if (run.dashed)
                            d = dashed_distance(d, s.start + length(c - s.a), g.dash_px * pixel);
                          const double half = 0.5 * run.width_px * pixel;
                          const double cover = std::clamp(0.5 + (half - d) / pixel, 0.0, 1.0);
                          // The strongest cover wins, ties to the first run: order-free.
                          if (cover > best || (cover == best && cover > 0 && s.run < best_run))
                            best = cover, best_run = s.run;
                        }
                      });
  return best > 0 ? opaque(g.runs[best_run].color, best) : Rgba{};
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
  t.tension_color = read_rgb(r, "tension_color", t.tension_color);
  t.compression_color = read_rgb(r, "compression_color", t.compression_color);
  r.string("width_by", width_by, {"none", "stress"});
  t.width_by_stress = width_by == "stress";
  r.boolean("dashed_compression", t.dashed_compression);
  r.number("dash_px", t.dash_px, 0.5, 1000);
}

}  // namespace tl
