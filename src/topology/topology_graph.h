// topology_graph.h — the integral topological graph of both eigenvector fields: degenerate
// points, the separatrices leaving them, and the domain boundary (paper §3.3, Fig. 2a).
//
// Degenerate points a few grid steps apart are merged into structures (degenerate_clusters.h).
// Every separatrix ray of every degenerate point is traced, in its own field, from the point
// itself (the polyline starts exactly at the point's coordinates, so lines meeting there
// share a vertex). A separatrix that runs into another degenerate point is often found from
// both ends; the second copy (same field, same two end points, every point within
// 10·snap_radius of the first) is dropped so that no sliver cells appear between them.
// Lines of one field may also converge (near parabolic sectors, or where the piecewise-linear
// field squeezes them together) until they cross back and forth within the integration
// error; a separatrix that comes closer than `join_distance` to an earlier one of the same
// field (away from degenerate points) is cut there and joined onto it (kJoinedLine).
#pragma once

#include <vector>

#include "field/mesh_boundary.h"
#include "topology/degenerate_clusters.h"
#include "topology/degenerate_points.h"
#include "topology/tensorline.h"

namespace tl {

struct TopologyParams {
  DegenerateParams degenerate;
  ClusterParams clusters;       // points a few grid steps apart become one structure
  TensorlineParams tensorline;  // 0 in snap_radius / closing_radius / steps: derived from the mesh
  bool trace_parabolic_rays = false;  // also trace rays inside parabolic sectors
  double join_distance = 0;           // 0: 0.1 × mean edge length
};

struct Separatrix {
  Tensorline line;
  int from = -1;  // degenerate point index
  int ray = -1;   // index into that point's rays
};

struct TopologyGraph {
  DegenerateSearch degenerate;
  std::vector<Separatrix> separatrices;
  std::vector<BoundaryLoop> boundary;
  TensorlineParams tensorline;  // the parameters used, after deriving defaults
  int duplicates_dropped = 0;
  int joined = 0;
};

// Fills unset (zero) tensorline parameters from the mesh: steps and radii relative to the
// mean edge length, the length cap relative to the domain's diagonal.
TensorlineParams derive_tensorline_params(const TensorField2& field, TensorlineParams p);

TopologyGraph compute_topology(const TensorField2& field, const MeshTensorSource& source,
                               const TopologyParams& params);

}  // namespace tl
