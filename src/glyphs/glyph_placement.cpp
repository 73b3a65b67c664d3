#include "glyphs/glyph_placement.h"

#include <algorithm>
#include <cmath>

#include "field/field_scale.h"
#include "field/geometry2.h"
#include "field/mesh_metrics.h"
#include "glyphs/superquadric.h"

namespace tl {

Ellipsoid tensor_ellipsoid(Vec2 at, const SymTensor2& t, const GlyphPlacementParams& params,
                           double scale, uint32_t cell) {
  const Eigen2 e = eigen_decompose(t);
  Ellipsoid g;
  g.centre = {at.x, at.y, 0};
  g.axis[0] = {e.major.x, e.major.y, 0};
  g.axis[1] = {e.minor.x, e.minor.y, 0};
  g.axis[2] = {0, 0, 1};
  // Eq. 2's F, or the eigenvalues themselves on the field's scale (kept above zero: a glyph
  // has a radius).
  const auto radius = [&](double lambda) {
    return params.eigenvalue_radii
               ? scale * std::max(std::abs(lambda) / params.mapping.lambda_ref, 1e-3)
               : scale * params.mapping(lambda);
  };
  g.radius[0] = radius(e.lambda1);
  g.radius[1] = radius(e.lambda2);
  g.radius[2] = params.thickness * std::min(g.radius[0], g.radius[1]);
  if (params.shape == GlyphShape::kSuperquadric)
    g.superquadric_alpha = superquadric_alpha(e.lambda1, e.lambda2, params.sharpness);
  g.cell = cell;
  g.tensor = t;
  return g;
}

std::vector<std::array<Vec2, 2>> cell_boundary_edges(const CellMesh& cell) {
  // Boundary edges are those of one triangle only; counted in a sorted list (no hashing).
  std::vector<std::pair<uint32_t, uint32_t>> edges;
  edges.reserve(cell.triangles.size() * 3);
  for (const auto& t : cell.triangles)
    for (int k = 0; k < 3; ++k)
      edges.emplace_back(std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3]));
  std::sort(edges.begin(), edges.end());
  std::vector<std::array<Vec2, 2>> out;
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j] == edges[i]) ++j;
    if (j - i == 1) out.push_back({cell.points[edges[i].first], cell.points[edges[i].second]});
    i = j;
  }
  return out;
}

namespace {

// The smallest superellipse gauge on segment ab (the frame's coordinates): the gauge is convex
// for α ≤ 2 (the section is convex), so a golden-section search finds it.
double segment_gauge(Vec2 a, Vec2 b, double alpha) {
  const auto at = [&](double u) {
    const Vec2 q = a + u * (b - a);
    return superquadric_gauge(q.x, q.y, alpha);
  };
  double lo = 0, hi = 1;
  constexpr double kGolden = 0.6180339887498949;
  double u1 = hi - kGolden * (hi - lo), u2 = lo + kGolden * (hi - lo);
  double f1 = at(u1), f2 = at(u2);
  for (int i = 0; i < 80; ++i) {
    if (f1 < f2) {
      hi = u2, u2 = u1, f2 = f1, u1 = hi - kGolden * (hi - lo), f1 = at(u1);
    } else {
      lo = u1, u1 = u2, f1 = f2, u2 = lo + kGolden * (hi - lo), f2 = at(u2);
    }
  }
  return std::min({at(0), at(1), f1, f2});
}

}  // namespace

double glyph_fit(const std::vector<std::array<Vec2, 2>>& boundary, const Ellipsoid& g) {
  // In the frame where the glyph's in-plane ellipse is the unit circle, a circle of radius k
  // about the origin misses every edge exactly when k ≤ the nearest edge's distance.
  const Vec2 c{g.centre.x, g.centre.y};
  const Vec2 u{g.axis[0].x, g.axis[0].y}, v{g.axis[1].x, g.axis[1].y};
  const auto to_unit = [&](Vec2 q) {
    const Vec2 d = q - c;
    return Vec2{dot(d, u) / g.radius[0], dot(d, v) / g.radius[1]};
  };
  // A superquadric with α ≤ 2 has a convex section: its own gauge (exact). With α > 2 the
  // section (concave) lies inside the unit circle, whose fit is a safe bound.
  const bool own_gauge = g.superquadric_alpha > 0 && g.superquadric_alpha <= 2;
  double best = INFINITY;
  for (const auto& e : boundary)
    best =
        std::min(best, own_gauge ? segment_gauge(to_unit(e[0]), to_unit(e[1]), g.superquadric_alpha)
                                 : distance_to_segment({0, 0}, to_unit(e[0]), to_unit(e[1])));
  return best;
}

namespace {

void scale_glyph(Ellipsoid& g, double factor) {
  for (double& r : g.radius) r *= factor;
}

// Behind each glyph, the circle it is the image of: a flat disc of radius `scale`, its tensor
// isotropic at λ_ref (so that it takes an isotropic tensor's colour).
void add_unit_circles(std::vector<Ellipsoid>& glyphs, double scale, double lambda_ref) {
  const std::size_t n = glyphs.size();
  for (std::size_t i = 0; i < n; ++i) {
    Ellipsoid disc = glyphs[i];
    disc.radius[0] = disc.radius[1] = scale;
    disc.radius[2] = 0.02 * scale;
    disc.superquadric_alpha = 0;
    disc.cell = kNoGlyphCell;
    disc.tensor = {lambda_ref, 0, lambda_ref};
    glyphs.push_back(disc);
  }
}

// A small sphere at every resampled cell boundary point (Fig. 3); its radius `radius`, or
// (auto) a quarter of the median point spacing, so that neighbours rarely touch.
std::vector<Ellipsoid> boundary_point_spheres(const TensorField2& field,
                                              const PointLocator& locator,
                                              const CellGeometry& cells, double radius) {
  if (!(radius > 0)) {
    std::vector<double> gaps;
    for (const auto& chain : cells.chains)
      for (std::size_t i = 0; i + 1 < chain.size(); ++i)
        gaps.push_back(length(chain[i + 1] - chain[i]));
    std::nth_element(gaps.begin(), gaps.begin() + gaps.size() / 2, gaps.end());
    radius = gaps.empty() ? 0.01 : gaps[gaps.size() / 2] / 4;
  }
  std::vector<Ellipsoid> spheres;
  for (const auto& chain : cells.chains)
    for (const Vec2& q : chain) {
      Ellipsoid e;
      e.centre = {q.x, q.y, 0};
      e.axis[0] = {1, 0, 0}, e.axis[1] = {0, 1, 0}, e.axis[2] = {0, 0, 1};
      e.radius[0] = e.radius[1] = e.radius[2] = radius;
      e.cell = kNoGlyphCell;
      e.tensor = interpolate(field, locator, q).value_or(SymTensor2{});
      spheres.push_back(e);
    }
  return spheres;
}

}  // namespace

std::vector<Ellipsoid> place_glyphs(const TensorField2& field, const PointLocator& locator,
                                    const CellGeometry& cells, const GlyphPlacementParams& p,
                                    GlyphPlacementStats* stats) {
  double spacing = 0;
  // Barycentroid glyphs: each at scale 1, and the scale at which it reaches kGlyphFill of the
  // room its cell gives it.
  std::vector<double> fit, area;
  std::vector<Ellipsoid> unit;
  if (p.placement == GlyphPlacement::kBarycentroids) {
    for (const CellMesh& c : cells.cells) {
      if (c.parameterization == Parameterization::kNone) continue;
      unit.push_back(tensor_ellipsoid(c.barycentroid, c.barycentroid_tensor, p, 1.0, c.cell));
      fit.push_back(kGlyphFill * glyph_fit(cell_boundary_edges(c), unit.back()));
      area.push_back(c.area);
    }
    // The scale itself (see the table in the header): for `shrink` the area-weighted lower
    // quartile of the fits, so that sliver cells (many, but little of the domain) do not set
    // it; for `scale` the smallest, so that every glyph fits at it.
    spacing = fit.empty()                 ? 0
              : p.fit == GlyphFit::kScale ? *std::min_element(fit.begin(), fit.end())
                                          : weighted_quantiles(fit, area, {0.25})[0];
  } else if (p.placement == GlyphPlacement::kVertices) {
    spacing = mean_edge_length(field.mesh);
  }
  const Box2 box = bounding_box(field.mesh.points);
  const double x0 = box.lo.x, y0 = box.lo.y, x1 = box.hi.x, y1 = box.hi.y;
  const double step_x = (x1 - x0) / p.grid_x, step_y = (y1 - y0) / p.grid_y;
  if (p.placement == GlyphPlacement::kGrid) spacing = std::min(step_x, step_y);
  const double scale =
      p.scale > 0 ? p.scale
      : p.placement == GlyphPlacement::kBarycentroids
          ? spacing
          : 0.4 * spacing / (p.eigenvalue_radii ? 1.0 : p.mapping.a + std::abs(p.mapping.sigma));
  GlyphPlacementStats st;
  st.scale = scale;

  std::vector<Ellipsoid> glyphs;
  switch (p.placement) {
    case GlyphPlacement::kBarycentroids:
      for (std::size_t i = 0; i < unit.size(); ++i) {
        Ellipsoid g = unit[i];
        if (p.fit == GlyphFit::kCell) {
          scale_glyph(g, fit[i]);
        } else if (p.fit == GlyphFit::kShrink) {
          scale_glyph(g, std::min(scale, fit[i]));
          st.shrunk += fit[i] < scale;
        } else if (p.fit == GlyphFit::kClip) {
          scale_glyph(g, scale);  // at the scale; the render cuts it at its cell's sides
          st.clipped += fit[i] < scale;
        } else {
          scale_glyph(g, scale);  // every glyph at the one scale (an explicit one may not fit)
        }
        glyphs.push_back(g);
      }
      break;
    case GlyphPlacement::kVertices:
      for (std::size_t i = 0; i < field.mesh.points.size(); ++i)
        glyphs.push_back(
            tensor_ellipsoid(field.mesh.points[i], field.tensors[i], p, scale, kNoGlyphCell));
      break;
    case GlyphPlacement::kBoundaryPoints:
      glyphs = boundary_point_spheres(field, locator, cells, p.scale);
      break;
    case GlyphPlacement::kGrid:
      for (int j = 0; j < p.grid_y; ++j)
        for (int i = 0; i < p.grid_x; ++i) {
          const Vec2 q{x0 + (i + 0.5) * step_x, y0 + (j + 0.5) * step_y};
          if (const auto t = interpolate(field, locator, q))
            glyphs.push_back(tensor_ellipsoid(q, *t, p, scale, kNoGlyphCell));
        }
      break;
  }
  if (p.unit_circle) add_unit_circles(glyphs, scale, p.mapping.lambda_ref);
  for (std::size_t i = 0; i < glyphs.size(); ++i) {
    const double ratio = std::max(glyphs[i].radius[0], glyphs[i].radius[1]) /
                         std::min(glyphs[i].radius[0], glyphs[i].radius[1]);
    st.min_axis_ratio = i == 0 ? ratio : std::min(st.min_axis_ratio, ratio);
    st.max_axis_ratio = std::max(st.max_axis_ratio, ratio);
  }
  if (stats) *stats = st;
  return glyphs;
}

}  // namespace tl
