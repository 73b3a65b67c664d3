// glyph_placement.h — where glyphs go and how big they are (§5.1, Fig. 5).
//
//   parameter  JSON key (scene "glyphs")  default            meaning
//   placement  "placement"   "barycentroids"  barycentroids (the paper: one per cell, at its
//                                             interior-distance centre) | vertices (every mesh
//                                             vertex) | grid (a regular grid, as VTK and teem
//                                             place them) | boundary-points (a small sphere at
//                                             every resampled cell boundary point, Fig. 3)
//   grid       "grid"        [16, 16]         columns and rows of the grid placement
//   scale      "scale"       0 (auto)         world units per unit of F(λ̂): radius_i = scale ·
//                                             F(λ̂_i) (Eq. 2, λ̂ = λ / λ_ref of the field's
//                                             scale). Auto, barycentroids: a glyph fills 0.9
//                                             of the room its cell gives its ellipse
//                                             (glyph_fit) in cells covering three quarters of
//                                             the domain — the area-weighted lower quartile, so
//                                             most glyphs keep the one scale and sizes compare,
//                                             and sliver cells (many, small) do not set it;
//                                             vertices, grid: the largest
//                                             possible glyph (radius (a + |σ|)·scale) is 0.4 ×
//                                             the mean mesh edge or the grid step; boundary
//                                             points: the sphere radius (auto: ¼ of the median
//                                             point spacing)
//   fit        "fit"         "scale"          how barycentroid glyphs meet their cells. scale:
//                                             one scale for all, small enough that every glyph
//                                             fits 0.9 of its cell's room (auto scale: the
//                                             smallest fit), so sizes compare across the figure
//                                             and none leaves its cell; shrink (old name
//                                             "overall"): the scale above, and a glyph that
//                                             would fill more than 0.9 of its cell's room is
//                                             shrunk (shape kept) to that — bigger glyphs, but
//                                             the shrunk ones are not at the scale; cell: every
//                                             glyph scaled to fill 0.9 of its own cell's room
//                                             (sizes no longer compare, shapes do); clip: every
//                                             glyph at the shrink's scale, and where one is
//                                             larger than its cell it is cut at the cell's
//                                             sides (the render misses it outside its cell:
//                                             sizes compare, and no glyph covers a neighbour)
//   radii      "radii"       "eq2"            eq2: radius_i = scale · F(λ̂_i) (Eq. 2, the paper's
//                                             glyphs); eigenvalues: scale · |λ_i| / λ_ref, the
//                                             tensor's own eigenvalues (Fig. 1: the 4:1 tensor
//                                             as a 4:1 ellipse), at least 0.001 · scale
//   unit_circle "unit_circle" false           true: behind each glyph the circle it is the
//                                             image of — a flat disc of radius scale (λ = λ_ref
//                                             in both directions), coloured as an isotropic
//                                             tensor (Fig. 1)
//   thickness  "thickness"   0.4              the out-of-plane radius, × the smaller in-plane one
//   mapping    "mapping"     {a:1, sigma:0.8} F of Eq. 2
//   shape      "shape"       "ellipsoid"      ellipsoid | superquadric (superquadric.h: its
//                                             section also tells definite from indefinite
//                                             tensors — tension and compression at once) |
//                                             cross (cross_glyph.h: the engineers' principal
//                                             stress crosses, flat on the plane, sized by the
//                                             eigenvalues: "radii" is "eigenvalues")
//   sharpness  "sharpness"   3                γ of the superquadric's exponent, (0, 10]
//
// Axes follow the eigenvectors (major first), the third axis is the plane's normal; the centre
// lies in the plane, so the upper half shows above the textured domain.
#pragma once

#include <array>
#include <vector>

#include "cells/cell_geometry.h"
#include "field/invariants.h"
#include "field/point_locator.h"
#include "glyphs/ellipsoid.h"

namespace tl {

enum class GlyphPlacement { kBarycentroids, kVertices, kGrid, kBoundaryPoints };
enum class GlyphShape { kEllipsoid, kSuperquadric, kCross };
enum class GlyphFit { kScale, kShrink, kCell, kClip };

struct GlyphPlacementParams {
  GlyphPlacement placement = GlyphPlacement::kBarycentroids;
  int grid_x = 16, grid_y = 16;
  double scale = 0;
  // Not yet `scale` by default: at Fig. 5a's segmentation the four cells at the centre give
  // their glyphs 0.25 of the scale's room, which leaves every other glyph about 10 px long.
  // Sizes that compare unless a scene asks otherwise (the glyphs-paper preset asks "shrink":
  // at one scale Fig. 5a's glyphs are a quarter of the size, set by its small central cells).
  GlyphFit fit = GlyphFit::kScale;
  double thickness = 0.4;
  bool eigenvalue_radii = false;  // "radii": "eigenvalues" (else Eq. 2's F)
  bool unit_circle = false;
  EigenvalueMapping mapping;
  GlyphShape shape = GlyphShape::kEllipsoid;
  double sharpness = 3;  // γ of superquadric.h
};

// The fraction of a cell's clearance a barycentroid glyph may reach.
inline constexpr double kGlyphFill = 0.9;

// An ellipsoid from a tensor at a point, radii scale·F(λ̂).
Ellipsoid tensor_ellipsoid(Vec2 at, const SymTensor2& t, const GlyphPlacementParams& params,
                           double scale, uint32_t cell);

// The boundary edges (outer loop and holes) of a cell's triangulation: those of one triangle.
std::vector<std::array<Vec2, 2>> cell_boundary_edges(const CellMesh& cell);
// The largest factor k such that the glyph's in-plane section (its radii times k about its
// centre) crosses none of the edges: with the centre inside the cell, the scaled section lies in
// it. Exact for an ellipse: it is the unit circle after dividing by the radii along its axes,
// and a circle misses a segment when its radius is below the segment's distance from the
// centre; a superquadric's section is fitted by its own gauge (exact, α ≤ 2) or the circle
// around it (α > 2, a safe bound).
double glyph_fit(const std::vector<std::array<Vec2, 2>>& boundary, const Ellipsoid& glyph);

struct GlyphPlacementStats {
  double scale = 0;  // the one scale used (world units per unit of F)
  int shrunk = 0;    // barycentroid glyphs shrunk to fit their cell
  int clipped = 0;   // barycentroid glyphs larger than their cell, cut at its sides (fit clip)
  double min_axis_ratio = 0, max_axis_ratio = 0;  // in-plane radii, larger over smaller
};

std::vector<Ellipsoid> place_glyphs(const TensorField2& field, const PointLocator& locator,
                                    const CellGeometry& cells, const GlyphPlacementParams& params,
                                    GlyphPlacementStats* stats = nullptr);

}  // namespace tl
