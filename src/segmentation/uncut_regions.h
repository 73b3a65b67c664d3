// uncut_regions.h — internal to src/segmentation/: mesh vertices grouped into regions that no
// line separates, so that locating one vertex of a region in the exact arrangement locates all
// of them.
//
// Two vertices joined by a mesh edge lie in the same face of the arrangement when the edge
// crosses no arrangement segment and neither end lies on one. The test here is conservative:
// an edge that comes within `tolerance` of a segment counts as cut (doubles cannot decide
// closer than rounding, and the exact arrangement has the last word: a vertex near a line is a
// region of its own and is located exactly). So every region lies in one face, and the face of
// each vertex is exactly the one CGAL would report for it — only the number of exact queries
// changes, from one per vertex to one per region.
//
//   UncutRegions r = uncut_regions(mesh.points, mesh_edges(mesh), members, group, segments, 1e-9);
//   // r.region[v]: a representative vertex (the lowest index of its region) for members, or
//   // kNotMember; r.representatives: each region's representative, ascending.
//
// Worked example: a 3 × 3 grid of vertices cut by one vertical segment between its first and
// second column gives two regions, {column 0} and {columns 1, 2}; a segment through the middle
// column's vertices leaves those three vertices as regions of one vertex each.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "field/mesh_edges.h"
#include "field/tensor_field.h"

namespace tl {

struct UncutRegions {
  static constexpr uint32_t kNotMember = UINT32_MAX;
  std::vector<uint32_t> region;           // per vertex: its region's representative vertex
  std::vector<uint32_t> representatives;  // ascending
};

// Regions of the vertices with member[v] set; an edge joins two members only when they have
// the same `group` (their face before the lines changed) and it passes no segment closer than
// `tolerance`.
UncutRegions uncut_regions(const std::vector<Vec2>& points,
                           const std::vector<std::array<uint32_t, 2>>& edges,
                           const std::vector<char>& member, const std::vector<int>& group,
                           const std::vector<std::array<Vec2, 2>>& segments, double tolerance);

}  // namespace tl
