#include "glyphs/glyph_placement.h"

#include <algorithm>
#include <cmath>

#include "field/mesh_metrics.h"

namespace tl {

Ellipsoid tensor_ellipsoid(Vec2 at, const SymTensor2& t, const GlyphPlacementParams& params,
                           double scale, uint32_t cell) {
  const Eigen2 e = eigen_decompose(t);
  Ellipsoid g;
  g.centre = {at.x, at.y, 0};
  g.axis[0] = {e.major.x, e.major.y, 0};
  g.axis[1] = {e.minor.x, e.minor.y, 0};
  g.axis[2] = {0, 0, 1};
  g.radius[0] = scale * params.mapping(e.lambda1);
  g.radius[1] = scale * params.mapping(e.lambda2);
  g.radius[2] = params.thickness * std::min(g.radius[0], g.radius[1]);
  g.cell = cell;
  g.tensor = t;
  return g;
}

double cell_clearance(const CellMesh& cell, Vec2 p) {
  // Boundary edges are those of one triangle only; counted in a sorted list (no hashing).
  std::vector<std::pair<uint32_t, uint32_t>> edges;
  edges.reserve(cell.triangles.size() * 3);
  for (const auto& t : cell.triangles)
    for (int k = 0; k < 3; ++k)
      edges.emplace_back(std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3]));
  std::sort(edges.begin(), edges.end());
  double best = INFINITY;
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && edges[j] == edges[i]) ++j;
    if (j - i == 1) {
      const Vec2 a = cell.points[edges[i].first], b = cell.points[edges[i].second];
      const Vec2 ab = b - a;
      const double len2 = dot(ab, ab);
      const double u = len2 > 0 ? std::clamp(dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
      best = std::min(best, length(p - (a + u * ab)));
    }
    i = j;
  }
  return best;
}

namespace {

double largest_in_plane_radius(const Ellipsoid& g) { return std::max(g.radius[0], g.radius[1]); }

void scale_glyph(Ellipsoid& g, double factor) {
  for (double& r : g.radius) r *= factor;
}

}  // namespace

std::vector<Ellipsoid> place_glyphs(const TensorField2& field, const PointLocator& locator,
                                    const CellGeometry& cells, const GlyphPlacementParams& p,
                                    GlyphPlacementStats* stats) {
  double spacing = 0;
  // Barycentroid glyphs: each cell's clearance and its glyph at scale 1.
  std::vector<double> clearance;
  std::vector<Ellipsoid> unit;
  if (p.placement == GlyphPlacement::kBarycentroids) {
    std::vector<double> fits;  // the scale at which each cell's glyph reaches kGlyphFill
    for (const CellMesh& c : cells.cells) {
      if (c.parameterization == Parameterization::kNone) continue;
      clearance.push_back(cell_clearance(c, c.barycentroid));
      unit.push_back(tensor_ellipsoid(c.barycentroid, c.barycentroid_tensor, p, 1.0, c.cell));
      fits.push_back(kGlyphFill * clearance.back() / largest_in_plane_radius(unit.back()));
    }
    if (!fits.empty()) {
      std::nth_element(fits.begin(), fits.begin() + fits.size() / 4, fits.end());
      spacing = fits[fits.size() / 4];  // the scale itself (see the table in the header)
    }
  } else if (p.placement == GlyphPlacement::kVertices) {
    spacing = mean_edge_length(field.mesh);
  }
  double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
  for (const Vec2& q : field.mesh.points)
    x0 = std::min(x0, q.x), y0 = std::min(y0, q.y), x1 = std::max(x1, q.x), y1 = std::max(y1, q.y);
  const double step_x = (x1 - x0) / p.grid_x, step_y = (y1 - y0) / p.grid_y;
  if (p.placement == GlyphPlacement::kGrid) spacing = std::min(step_x, step_y);
  const double scale = p.scale > 0 ? p.scale
                       : p.placement == GlyphPlacement::kBarycentroids
                           ? spacing
                           : 0.4 * spacing / (p.mapping.a + std::abs(p.mapping.sigma));
  GlyphPlacementStats st;
  st.scale = scale;

  std::vector<Ellipsoid> glyphs;
  switch (p.placement) {
    case GlyphPlacement::kBarycentroids:
      for (std::size_t i = 0; i < unit.size(); ++i) {
        Ellipsoid g = unit[i];
        const double fit = kGlyphFill * clearance[i] / largest_in_plane_radius(g);
        if (p.fit_each_cell) {
          scale_glyph(g, fit);
        } else {
          scale_glyph(g, std::min(scale, fit));
          st.shrunk += fit < scale;
        }
        glyphs.push_back(g);
      }
      break;
    case GlyphPlacement::kVertices:
      for (std::size_t i = 0; i < field.mesh.points.size(); ++i)
        glyphs.push_back(
            tensor_ellipsoid(field.mesh.points[i], field.tensors[i], p, scale, kNoGlyphCell));
      break;
    case GlyphPlacement::kBoundaryPoints: {
      // Spheres, so the radius is the same on all three axes; auto-sized from the typical
      // spacing of the resampled points so that neighbours rarely touch.
      double radius = p.scale;
      if (!(radius > 0)) {
        std::vector<double> gaps;
        for (const auto& chain : cells.chains)
          for (std::size_t i = 0; i + 1 < chain.size(); ++i)
            gaps.push_back(length(chain[i + 1] - chain[i]));
        std::nth_element(gaps.begin(), gaps.begin() + gaps.size() / 2, gaps.end());
        radius = gaps.empty() ? 0.01 : gaps[gaps.size() / 2] / 4;
      }
      for (const auto& chain : cells.chains)
        for (const Vec2& q : chain) {
          Ellipsoid e;
          e.centre = {q.x, q.y, 0};
          e.axis[0] = {1, 0, 0}, e.axis[1] = {0, 1, 0}, e.axis[2] = {0, 0, 1};
          e.radius[0] = e.radius[1] = e.radius[2] = radius;
          e.cell = kNoGlyphCell;
          e.tensor = interpolate(field, locator, q).value_or(SymTensor2{});
          glyphs.push_back(e);
        }
      break;
    }
    case GlyphPlacement::kGrid:
      for (int j = 0; j < p.grid_y; ++j)
        for (int i = 0; i < p.grid_x; ++i) {
          const Vec2 q{x0 + (i + 0.5) * step_x, y0 + (j + 0.5) * step_y};
          if (const auto t = interpolate(field, locator, q))
            glyphs.push_back(tensor_ellipsoid(q, *t, p, scale, kNoGlyphCell));
        }
      break;
  }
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
