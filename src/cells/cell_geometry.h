// cell_geometry.h — what the renderer needs of each cell (paper §5 "Preprocessing", §5.1,
// §5.2): resampled boundaries, a constrained Delaunay triangulation, texture coordinates
// (s, t) and a barycentroid for the glyph.
//
//   CellGeometry g = build_cell_geometry(field, segmentation, CellParams{});
//   for (const CellMesh& c : g.cells) ... c.points, c.st, c.triangles, c.barycentroid ...
//
// Parameterization per cell (`CellMesh::parameterization`):
//   kQuad      quad cells, and boundary cells with four identifiable sides (the boundary run is
//              split at corners turning more than `corner_angle_degrees`): the unit-square
//              map of parameterize.h (t constant along major sides, s along minor sides);
//   kFallback  every other cell: s and t are coordinates along the major and minor
//              eigenvectors at the barycentroid, scaled into [0, 1] by the cell's extent —
//              enough for isotropic patterns (noise);
//   kNone      a cell that could not be triangulated (reported, never rendered as garbage):
//              its points, st, tensors and triangles are all empty.
// In every state `st` and `tensors` hold one value per point, and
// outer_points ≤ boundary_points ≤ points.size() (the cache decoder checks exactly this).
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "cells/resample.h"
#include "field/eigen2.h"
#include "segmentation/segmentation.h"

namespace tl {

struct CellParams {
  ResampleParams resample;
  double steiner_spacing = 0;  // 0: d_max
  double corner_angle_degrees = 30;
};

enum class Parameterization { kQuad, kFallback, kNone };
const char* to_string(Parameterization p);

struct CellMesh {
  uint32_t cell = 0;  // Segmentation::cells index (= Cell::id)
  CellClass cls = CellClass::kOther;
  Parameterization parameterization = Parameterization::kNone;
  std::vector<Vec2> points;                        // outer loop, hole loops, then interior
  std::vector<Vec2> st;                            // per point
  std::vector<SymTensor2> tensors;                 // the field's tensor at each point
  std::vector<std::array<uint32_t, 3>> triangles;  // counter-clockwise in (x, y)
  std::size_t outer_points = 0;     // the first points: the outer loop's distinct points, in order
  std::size_t boundary_points = 0;  // outer and hole loops
  Vec2 barycentroid;
  SymTensor2 barycentroid_tensor;
  Eigen2 frame;  // eigen analysis at the barycentroid
  double area = 0;
  int flipped = 0;  // triangles with negative area in (s, t) of a rejected quad map

  bool operator==(const CellMesh&) const = default;
};

struct CellGeometryStats {
  double seconds = 0;
  int kept_by_angle = 0;
  std::size_t vertices = 0, triangles = 0;
  int quad = 0, fallback = 0, none = 0;
  double d_min = 0, d_max = 0;

  bool operator==(const CellGeometryStats&) const = default;
};

struct CellGeometry {
  std::vector<std::vector<Vec2>> chains;  // the segmentation's chains, resampled
  std::vector<CellMesh> cells;
  CellGeometryStats stats;

  bool operator==(const CellGeometry&) const = default;
};

CellGeometry build_cell_geometry(const TensorField2& field, const Segmentation& seg,
                                 const CellParams& params = {});

}  // namespace tl
