#include "glyphs/glyph_placement.h"

#include <algorithm>
#include <cmath>

#include "field/field_summary.h"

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

std::vector<Ellipsoid> place_glyphs(const TensorField2& field, const PointLocator& locator,
                                    const CellGeometry& cells, const GlyphPlacementParams& p) {
  double spacing = 0;
  if (p.placement == GlyphPlacement::kBarycentroids) {
    std::vector<double> areas;
    for (const CellMesh& c : cells.cells)
      if (c.parameterization != Parameterization::kNone) areas.push_back(c.area);
    if (!areas.empty()) {
      std::nth_element(areas.begin(), areas.begin() + areas.size() / 2, areas.end());
      spacing = std::sqrt(areas[areas.size() / 2]);
    }
  } else if (p.placement == GlyphPlacement::kVertices) {
    spacing = mean_edge_length(field.mesh);
  }
  double x0 = INFINITY, y0 = INFINITY, x1 = -INFINITY, y1 = -INFINITY;
  for (const Vec2& q : field.mesh.points)
    x0 = std::min(x0, q.x), y0 = std::min(y0, q.y), x1 = std::max(x1, q.x), y1 = std::max(y1, q.y);
  const double step_x = (x1 - x0) / p.grid_x, step_y = (y1 - y0) / p.grid_y;
  if (p.placement == GlyphPlacement::kGrid) spacing = std::min(step_x, step_y);
  const double scale =
      p.scale > 0 ? p.scale : 0.4 * spacing / (p.mapping.a + std::abs(p.mapping.sigma));

  std::vector<Ellipsoid> glyphs;
  switch (p.placement) {
    case GlyphPlacement::kBarycentroids:
      for (const CellMesh& c : cells.cells) {
        if (c.parameterization == Parameterization::kNone) continue;
        const double own = 0.3 * std::sqrt(c.area) / (p.mapping.a + std::abs(p.mapping.sigma));
        glyphs.push_back(tensor_ellipsoid(c.barycentroid, c.barycentroid_tensor, p,
                                          p.fit_each_cell ? own : scale, c.cell));
      }
      break;
    case GlyphPlacement::kVertices:
      for (std::size_t i = 0; i < field.mesh.points.size(); ++i)
        glyphs.push_back(
            tensor_ellipsoid(field.mesh.points[i], field.tensors[i], p, scale, kNoGlyphCell));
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
  return glyphs;
}

}  // namespace tl
