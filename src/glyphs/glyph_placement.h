// glyph_placement.h — where glyphs go and how big they are (§5.1, Fig. 5).
//
//   parameter  JSON key (scene "glyphs")  default            meaning
//   placement  "placement"   "barycentroids"  barycentroids (the paper: one per cell, at its
//                                             interior-distance centre) | vertices (every mesh
//                                             vertex) | grid (a regular grid, as VTK and teem
//                                             place them) | boundary-points (a small sphere at
//                                             every resampled cell boundary point, Fig. 3)
//   grid       "grid"        [16, 16]         columns and rows of the grid placement
//   scale      "scale"       0 (auto)         world units per unit of F(λ): radius_i = scale ·
//                                             F(λ_i) (Eq. 2). Auto: the largest possible glyph
//                                             (radius (a + |σ|)·scale) is 0.4 × the spacing
//                                             (√ of the median cell area, the mean mesh edge, or
//                                             the grid step); boundary points: the sphere
//                                             radius (auto: ¼ of the median point spacing)
//   fit        "fit"         "overall"        overall: one scale for all glyphs (sizes compare
//                                             across the image); cell: barycentroid glyphs are
//                                             scaled each to fit its own cell (largest radius
//                                             0.3·√area), shapes still compare
//   thickness  "thickness"   0.4              the out-of-plane radius, × the smaller in-plane one
//   mapping    "mapping"     {a:1, sigma:0.5} F of Eq. 2
//
// Axes follow the eigenvectors (major first), the third axis is the plane's normal; the centre
// lies in the plane, so the upper half shows above the textured domain.
#pragma once

#include <vector>

#include "cells/cell_geometry.h"
#include "field/invariants.h"
#include "field/point_locator.h"
#include "glyphs/ellipsoid.h"

namespace tl {

enum class GlyphPlacement { kBarycentroids, kVertices, kGrid, kBoundaryPoints };

struct GlyphPlacementParams {
  GlyphPlacement placement = GlyphPlacement::kBarycentroids;
  int grid_x = 16, grid_y = 16;
  double scale = 0;
  bool fit_each_cell = false;
  double thickness = 0.4;
  EigenvalueMapping mapping;
};

// An ellipsoid from a tensor at a point, radii scale·F(λ).
Ellipsoid tensor_ellipsoid(Vec2 at, const SymTensor2& t, const GlyphPlacementParams& params,
                           double scale, uint32_t cell);

std::vector<Ellipsoid> place_glyphs(const TensorField2& field, const PointLocator& locator,
                                    const CellGeometry& cells, const GlyphPlacementParams& params);

}  // namespace tl
