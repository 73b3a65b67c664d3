#include "pipeline/figure_outputs.h"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "core/error.h"
#include "core/file_names.h"
#include "core/output_kinds.h"
#include "figure/cairo_figure.h"
#include "figure/svg_figure.h"
#include "pipeline/color_ranges.h"

namespace tl {
namespace {

const Rgb kOutline{0.1, 0.1, 0.1};

// "major eigenvalue λ₁ (MPa)": what a colour bar's title says of its scalar.
std::string scalar_title(Scalar s, const std::string& unit) {
  const auto with = [&](const std::string& name, const std::string& u) {
    return u.empty() ? name : name + " (" + u + ")";
  };
  switch (s) {
    case Scalar::kLambda1:
      return with("major eigenvalue λ₁", unit);
    case Scalar::kLambda2:
      return with("minor eigenvalue λ₂", unit);
    case Scalar::kTau:
      return with("shear τ = |λ₁ − λ₂|", unit);
    case Scalar::kTauR:
      return "relative shear τR";
    case Scalar::kDet:
      return with("det = λ₁λ₂", unit.empty() ? "" : unit + "²");
    case Scalar::kTrace:
      return with("trace λ₁ + λ₂", unit);
    case Scalar::kVonMises:
      return with("von Mises stress (plane stress)", unit);
    case Scalar::kTresca:
      return with("Tresca stress (plane stress)", unit);
    case Scalar::kMaxPrincipal:
      return with("largest principal stress λ₁", unit);
    case Scalar::kMaxAbsPrincipal:
      return with("principal stress of largest |σ|", unit);
    case Scalar::kHydrostatic:
      return with("mean in-plane stress (λ₁ + λ₂)/2", unit);
  }
  return to_string(s);
}

// Every scalar colour of the scene once (same scalar, map and range), bottom layer first, the
// glyphs' last; λ1 and λ2 on one range and map (color_ranges.h) share one bar that says so.
std::vector<ColorBarSpec> color_bars(const PreparedScene& p, const std::string& unit) {
  std::vector<const ScalarColorLayer*> found;
  const auto add = [&](const ScalarColorLayer& c) { found.push_back(&c); };
  const auto add_pattern = [&](const PatternColor& c) {
    if (c.by_scalar) add(*c.by_scalar);
  };
  for (const PreparedLayer& l : p.layers)
    std::visit(
        [&](const auto& k) {
          using K = std::decay_t<decltype(k)>;
          if constexpr (std::is_same_v<K, ScalarColorLayer>) add(k);
          if constexpr (std::is_same_v<K, StripeLayer> || std::is_same_v<K, KnitLayer> ||
                        std::is_same_v<K, ShearLayer> || std::is_same_v<K, TrajectoryLayer>)
            add_pattern(k.color);
          if constexpr (std::is_same_v<K, WeaveLayer>) {
            add_pattern(k.major_color);
            add_pattern(k.minor_color);
          }
        },
        l.layer.kind);
  if (!p.glyphs.empty() && !p.glyph_art) add(p.glyph_style.color);  // crosses: sign colours
  std::vector<ColorBarSpec> bars;
  std::vector<Scalar> shown;  // the scalar of each bar
  const std::string both =
      "eigenvalues λ₁, λ₂, one range" + (unit.empty() ? "" : " (" + unit + ")");
  for (const ScalarColorLayer* c : found) {
    ColorBarSpec b{scalar_title(c->scalar, unit), c->lo, c->hi, c->map};
    bool seen = false;
    for (std::size_t k = 0; k < bars.size() && !seen; ++k) {
      const ColorBarSpec& o = bars[k];
      if (o.lo != b.lo || o.hi != b.hi || o.map != b.map) continue;
      if (o.title == b.title || o.title == both) {
        seen = true;
      } else if (quantity_of(shown[k]) == quantity_of(c->scalar)) {
        bars[k].title = both;
        seen = true;
      }
    }
    if (!seen) bars.push_back(b), shown.push_back(c->scalar);
  }
  return bars;
}

// World points to the render's pixels through the camera (world_to_ndc, then the image size
// and the crop's origin).
struct Projection {
  std::array<double, 16> m;
  double width, height, x0, y0;
  FigPoint operator()(Vec2 p) const {
    const double x = m[0] * p.x + m[1] * p.y + m[3], y = m[4] * p.x + m[5] * p.y + m[7],
                 w = m[12] * p.x + m[13] * p.y + m[15];
    return {x / w * width - x0, y / w * height - y0};
  }
};

FigGroup line_group(const char* id, const Segmentation& seg, const Projection& to_px,
                    const std::function<bool(const SegLine&)>& take, FigStroke stroke) {
  FigGroup g{id, false, {}, {}};
  for (const SegLine& line : seg.lines) {
    if (!take(line) || line.points.size() < 2) continue;
    FigPath path{{}, false, stroke, std::nullopt};
    for (const Vec2& q : line.points) path.points.push_back(to_px(q));
    g.items.push_back(std::move(path));
  }
  return g;
}

// One topology layer as vector groups, and its legend entries for what it shows.
void add_topology(const TopologyLayer& t, const PreparedScene& p, const Projection& to_px,
                  double line_pt, std::vector<FigGroup>& groups, std::vector<LegendEntry>& legend) {
  const Segmentation& seg = p.stages.segmentation;
  const double per_px = line_pt / std::max(t.line_width_px, 1e-9);  // the layer's proportions
  const auto push = [&](FigGroup g, LegendEntry entry) {
    if (g.items.empty()) return;
    groups.push_back(std::move(g));
    const bool listed = std::any_of(legend.begin(), legend.end(),
                                    [&](const LegendEntry& e) { return e.label == entry.label; });
    if (!listed) legend.push_back(std::move(entry));
  };
  const auto origin = [](LineOrigin o) { return [o](const SegLine& l) { return l.origin == o; }; };
  if (t.domain_boundary)
    push(line_group("domain-boundary", seg, to_px, origin(LineOrigin::kBoundary),
                    {t.refinement_color, line_pt}),
         {LegendSymbol::kLine, t.refinement_color, "domain boundary"});
  if (t.refinement_lines)
    push(line_group("refinement-lines", seg, to_px, origin(LineOrigin::kRefinement),
                    {t.refinement_color, line_pt}),
         {LegendSymbol::kLine, t.refinement_color, "refinement line"});
  if (t.separatrices) {
    for (EigenField f : {EigenField::kMajor, EigenField::kMinor}) {
      const bool major = f == EigenField::kMajor;
      const Rgb color = major ? t.major_color : t.minor_color;
      push(line_group(major ? "major-separatrices" : "minor-separatrices", seg, to_px,
                      [f](const SegLine& l) {
                        return l.origin == LineOrigin::kSeparatrix && l.field == f;
                      },
                      {color, line_pt}),
           {LegendSymbol::kLine, color, major ? "major separatrix" : "minor separatrix"});
    }
  }
  if (t.degenerate_points) {
    FigGroup wedges{"wedges", false, {}, {}}, trisectors{"trisectors", false, {}, {}};
    const double r = t.point_radius_px * per_px;
    for (const DegeneratePoint& d : seg.degenerate.points) {
      if (d.index2 == 0) continue;  // cancelled: no eigenvector pattern to mark
      const bool wedge = d.index2 > 0;
      (wedge ? wedges : trisectors)
          .items.push_back(FigCircle{to_px(d.position),
                                     r,
                                     {kOutline, 0.25 * line_pt},
                                     wedge ? t.wedge_color : t.trisector_color});
    }
    push(std::move(wedges), {LegendSymbol::kDisc, t.wedge_color, "wedge (degenerate point)"});
    push(std::move(trisectors),
         {LegendSymbol::kDisc, t.trisector_color, "trisector (degenerate point)"});
  }
  if (t.boundary_points) {
    FigGroup g{"boundary-points", false, {}, {}};
    for (const auto& chain : p.stages.cells.chains)
      for (const Vec2& q : chain)
        g.items.push_back(
            FigCircle{to_px(q), t.boundary_point_radius_px * per_px, {}, t.boundary_point_color});
    push(std::move(g), {LegendSymbol::kDot, t.boundary_point_color, "cell boundary point"});
  }
  if (t.hanging_nodes) {
    FigGroup g{"hanging-nodes", false, {}, {}};
    for (const Cell& c : seg.cells)
      for (const Vec2& q : c.hanging_nodes)
        g.items.push_back(FigCircle{
            to_px(q), t.hanging_node_radius_px * per_px, {t.hanging_node_color, line_pt}, {}});
    push(std::move(g), {LegendSymbol::kRing, t.hanging_node_color, "hanging node"});
  }
}

// A line-art run as a vector path: widths and dashes from its pixels at `pt` points a pixel.
FigPath art_path(const ArtRun& run, const Projection& to_px, double pt, double dash_px) {
  FigPath path{{}, false, {run.color, run.width_px * pt, run.dashed ? dash_px * pt : 0}, {}};
  for (const Vec2& q : run.points) path.points.push_back(to_px(q));
  return path;
}

FigPath art_triangle(const ArtTriangle& t, const Projection& to_px) {
  return FigPath{{to_px(t.a), to_px(t.b), to_px(t.c)}, true, {}, t.color};
}

// One trajectories layer as vector groups, one per field (each run a path: widths and dashes
// in points from the layer's pixels at the film's dpi, so the page's lines are the render's).
void add_trajectories(const PreparedLayer& l, const Projection& to_px, double dpi,
                      std::vector<FigGroup>& groups, std::vector<LegendEntry>& legend) {
  const auto& t = std::get<TrajectoryLayer>(l.layer.kind);
  const double pt = 72.0 / dpi;
  const auto list = [&](LegendEntry entry) {
    if (std::none_of(legend.begin(), legend.end(),
                     [&](const LegendEntry& e) { return e.label == entry.label; }))
      legend.push_back(std::move(entry));
  };
  for (EigenField f : t.fields) {
    const bool major = f == EigenField::kMajor;
    FigGroup g{major ? "major-trajectories" : "minor-trajectories", false, {}, {}};
    bool tension = false, compression = false;
    for (const ArtRun& run : l.trajectories->art.runs) {
      if (group_field(run.group) != f || run.points.size() < 2) continue;
      g.items.push_back(art_path(run, to_px, pt, l.trajectories->art.dash_px));
      (group_compression(run.group) ? compression : tension) = true;
    }
    if (g.items.empty()) continue;
    groups.push_back(std::move(g));
    if (!t.color_by_sign)
      list({LegendSymbol::kLine, major ? t.major_color : t.minor_color,
            major ? "major stress trajectory" : "minor stress trajectory"});
    if (t.color_by_sign && tension) list({LegendSymbol::kLine, t.tension_color, "tension (σ > 0)"});
    if (t.color_by_sign && compression)
      list({LegendSymbol::kLine, t.compression_color, "compression (σ < 0)", t.dashed_compression});
  }
}

// Cross glyphs as one vector group (bars, then heads), and their legend entries.
void add_cross_glyphs(const PreparedScene& p, const Projection& to_px, double dpi,
                      std::vector<FigGroup>& groups, std::vector<LegendEntry>& legend) {
  const LineArt& art = *p.glyph_art;
  FigGroup g{"glyph-crosses", false, {}, {}};
  bool seen[2] = {false, false};
  for (const ArtRun& run : art.runs) {
    g.items.push_back(art_path(run, to_px, 72.0 / dpi, art.dash_px));
    seen[run.group] = true;
  }
  for (const ArtTriangle& t : art.triangles) g.items.push_back(art_triangle(t, to_px));
  if (g.items.empty()) return;
  groups.push_back(std::move(g));
  const CrossGlyphStyle& s = p.glyph_style.cross;
  if (seen[kCrossTension])
    legend.push_back({LegendSymbol::kLine, s.tension_color, "tension: arrows out (σ > 0)"});
  if (seen[kCrossCompression])
    legend.push_back({LegendSymbol::kLine, s.compression_color, "compression: arrows in (σ < 0)"});
}

bool is_vector_overlay(const PreparedLayer& l) {
  return std::holds_alternative<TopologyLayer>(l.layer.kind) ||
         std::holds_alternative<TrajectoryLayer>(l.layer.kind);
}

}  // namespace

bool is_figure_output(const std::string& file, const SceneDesc& scene) {
  const std::optional<OutputKind> kind = output_kind(file);
  if (!kind) return false;
  return output_format(*kind).page || (scene.annotations && output_format(*kind).preview);
}

bool has_vector_overlay(const std::vector<PreparedLayer>& layers) {
  return std::any_of(layers.begin(), layers.end(), is_vector_overlay);
}

std::vector<PreparedLayer> layers_without_vector_overlays(
    const std::vector<PreparedLayer>& layers) {
  std::vector<PreparedLayer> out;
  for (const PreparedLayer& l : layers)
    if (!is_vector_overlay(l)) out.push_back(l);
  return out;
}

FigureContent figure_content(const PreparedScene& p) {
  const SceneDesc& scene = p.scene;
  const RenderSettings& s = p.settings;
  FigureContent c;
  c.image_width = s.window.width(), c.image_height = s.window.height();
  c.dpi = scene.film.dpi;
  c.title = scene.title;
  const std::string unit = scene.field.unit.empty() ? p.stages.field.unit : scene.field.unit;
  const std::optional<AnnotationsDesc>& a = scene.annotations;
  const Projection to_px{p.camera.world_to_ndc(), static_cast<double>(s.width),
                         static_cast<double>(s.height), static_cast<double>(s.window.x0),
                         static_cast<double>(s.window.y0)};
  const double line_pt = a ? a->line_width_pt : AnnotationsDesc{}.line_width_pt;
  bool topology = false, trajectories = false;
  for (const PreparedLayer& l : p.layers) {
    if (const auto* t = std::get_if<TopologyLayer>(&l.layer.kind))
      add_topology(*t, p, to_px, line_pt, c.overlay, c.topology_legend), topology = true;
    if (l.trajectories)
      add_trajectories(l, to_px, c.dpi, c.overlay, c.topology_legend), trajectories = true;
  }
  if (p.glyph_art) add_cross_glyphs(p, to_px, c.dpi, c.overlay, c.topology_legend);
  if (trajectories || p.glyph_art)
    c.legend_title = topology || (trajectories && p.glyph_art) ? "lines"
                     : trajectories                            ? "trajectories"
                                                               : "principal stresses";
  if (!a) return c;
  c.color_bars = color_bars(p, unit);
  const double world_per_pixel = p.camera.world_per_pixel();
  if (a->scale_bar == Choice::kOn && world_per_pixel == 0)
    throw InputError(scene.path, "annotations.scale_bar",
                     "a perspective camera has no single scale for a scale bar",
                     "use an orthographic camera, or \"scale_bar\": false");
  if (a->scale_bar != Choice::kOff && world_per_pixel > 0)
    c.scale_bar = ScaleBarSpec{world_per_pixel, scene.field.length_unit};
  // The glyph key: radii scale·F(λ / λref) (Eq. 2) at the figure's scale, when all glyphs
  // share one scale (sizes compare) and the camera has one scale.
  if (scene.glyphs && !p.glyphs.empty() && p.glyph_scale > 0 && world_per_pixel > 0 &&
      !p.glyph_art && scene.glyphs->placement.fit != GlyphFit::kCell) {
    EigenvalueMapping f = scene.glyphs->placement.mapping;
    f.lambda_ref = p.field_scale.lambda_ref;
    const double pt = p.glyph_scale / world_per_pixel * 72.0 / c.dpi;  // per unit of F
    const double up = f(f.lambda_ref), down = f(-f.lambda_ref);
    c.glyph_legend = GlyphLegendSpec{
        {{pt * up, pt * up, "λ₁ = λ₂ = +λref (tension)"},
         {pt * up, pt * down, "λ₁ = +λref, λ₂ = −λref (shear)"},
         {pt * down, pt * down, "λ₁ = λ₂ = −λref (compression)"}},
        fmt::format("λref = {:.3g}{}; {}", f.lambda_ref, unit.empty() ? "" : " " + unit,
                    p.glyphs_shrunk > 0
                        ? fmt::format("{} glyphs shrunk to fit their cells", p.glyphs_shrunk)
                    : p.glyphs_clipped > 0
                        ? fmt::format("every glyph at this scale, {} cut at their cells' sides",
                                      p.glyphs_clipped)
                        : std::string("every glyph at this scale"))};
  }
  return c;
}

void write_figure(const std::string& file, const FigureDoc& doc, const FigureCanvas& render,
                  const std::string& software) {
  const std::optional<OutputKind> kind = output_kind(file);
  if (kind == OutputKind::kPdf)
    write_figure_pdf(file, doc, render, software);
  else if (kind == OutputKind::kSvg)
    write_figure_svg(file, doc, render, software);
  else
    write_figure_raster(file, doc, render, software);
}

}  // namespace tl
