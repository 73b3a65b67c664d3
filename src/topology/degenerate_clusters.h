// degenerate_clusters.h — degenerate points a few grid steps apart are one structure.
//
// Linear interpolation cannot represent an isotropic point of higher order (the one-point
// load's centre, index +1): it splits it into two to four first-order points one grid step
// apart, nearly degenerate linearizations whose separatrices leave along directions the field
// around them does not have. Topology simplification (Tricoche, Scheuermann & Hagen 2001)
// treats such a cluster as one structure characterised by its index, read from the field
// around it rather than from any one linearization:
//
//   1. clusters: single linkage — points closer than `radius` (default 3 mean edge lengths)
//      to another point of the cluster belong to it; a lone point is a cluster of one, and
//      is replaced only where its loop winds twice (an isotropic point of index +1 on a mesh
//      vertex is found once, by one triangle, as a wedge: the one-point load's centre on a
//      grid split along alternating diagonals);
//   2. the loop: a circle around the members' mean, of radius (largest member distance +
//      1.5 mean edge lengths), sampled at `loop_samples` points (refined while a step of the
//      angle is above π/2); if it leaves the domain or meets an isotropic tensor, the cluster
//      is left as it is;
//   3. the index: the winding w of φ = atan2(β, α) (α = (T11 − T22)/2, β = T12) along the loop,
//      counter-clockwise; the eigenvectors turn by w·π, the index is w/2:
//        w = +1 wedge, −1 trisector: one structure at the mean position, its linearization the
//               first Fourier mode of α and β on the loop, its separatrices classified from it
//               (degenerate_points.h) and traced from outside the loop;
//        w = +2 centre, node or spiral: no separatrices. Its "spokes" are four lines of the
//               field closer to radial on the loop, at 0°, 90°, 180°, 270°, traced outward:
//               refinement lines, not topology, so that cells around it are sectors (radial
//               cells) that refinement cuts into rings (circular cells);
//        w = 0  cancelled (a wedge–trisector pair): nothing is traced;
//        other  higher order: nothing is traced (reported).
//   Lines that come within max(snap radius, structure radius) of it end at it.
//
// Worked example: the one-point load cut at z = 0.5, 257² vertices, has three wedges within
// 0.0055 of the axis (δ = 0.0014, 0.0029, 0.0029, whose index sum would be +3/2); the loop of
// radius 0.017 around them winds twice (w = 2): one centre, minor field radial, four spokes.
#pragma once

#include "topology/degenerate_points.h"
#include "topology/eigen_field.h"

namespace tl {

struct ClusterParams {
  bool merge = true;
  double radius = 0;  // 0: 3 × mean edge length
  int loop_samples = 720;

  bool operator==(const ClusterParams&) const = default;
};

// Twice the Poincaré index of the field along a counter-clockwise circle; false (and w
// untouched) when the circle leaves the domain or passes an isotropic tensor.
bool winding_index2(const TensorSource& source, Vec2 centre, double radius, int samples, int& w);

// Replaces clusters in `search.points` by structures (in place; single points are kept as they
// are). `mean_edge` is the mesh's mean edge length.
void merge_degenerate_clusters(const TensorSource& source, DegenerateSearch& search,
                               const ClusterParams& params, double mean_edge,
                               const DegenerateParams& degenerate = {});

}  // namespace tl
