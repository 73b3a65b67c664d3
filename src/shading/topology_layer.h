// topology_layer.h — the segmentation drawn over the image (paper Fig. 2, 3): separatrices as
// ribbons of a constant width in pixels (major red, minor blue), refinement lines, degenerate
// points as discs marked by type, and the cells' resampled boundary points as small dots.
//
//   parameter               JSON key                  default          meaning
//   separatrices            "separatrices"            true             draw separatrices
//   refinement_lines        "refinement_lines"        false            draw refinement lines
//   domain_boundary         "domain_boundary"         false            draw the domain's boundary
//   line_width_px           "line_width_px"           2                ribbon width, pixels
//   major_color             "major_color"             [0.8,0.05,0.05]  major separatrices
//   minor_color             "minor_color"             [0.05,0.15,0.8]  minor separatrices
//   refinement_color        "refinement_color"        [0.35,0.35,0.35] refinement lines, boundary
//   degenerate_points       "degenerate_points"       true             discs at degenerate points
//   point_radius_px         "point_radius_px"         5                their radius, pixels
//   wedge_color             "wedge_color"             [1,0.75,0]       wedges (δ > 0)
//   trisector_color         "trisector_color"         [0,0.6,0.2]      trisectors (δ < 0)
//   boundary_points         "boundary_points"         false            the resampled cell
//                                                                      boundary points (Fig. 3)
//   boundary_point_radius_px "boundary_point_radius_px" 1.5            their radius, pixels
//   boundary_point_color    "boundary_point_color"    [0.1,0.1,0.1]
//   hanging_nodes           "hanging_nodes"           false            a ring around every hanging
//                                                                      node (a side running on
//                                                                      through a T-junction,
//                                                                      Fig. 4d)
//   hanging_node_radius_px  "hanging_node_radius_px"  6                the ring's radius, pixels
//   hanging_node_color      "hanging_node_color"      [0.85,0.05,0.6]
//
// Everything is transparent except the marks, so the layer goes on top of a pattern. Widths
// are in pixels at the hit (the sample's world-per-pixel size), so marks keep their width under
// any zoom; edges are antialiased over one pixel. The geometry comes from the segmentation and
// the cells and is indexed in a uniform grid, so a sample looks only at nearby segments.
#pragma once

#include <memory>
#include <vector>

#include "cells/cell_geometry.h"
#include "segmentation/segmentation.h"
#include "shading/color.h"
#include "shading/layer_params.h"
#include "shading/shading_point.h"

namespace tl {

struct TopologyGeometry;  // the indexed marks (topology_layer.cpp)

struct TopologyLayer {
  static constexpr const char* kType = "topology";
  bool separatrices = true, refinement_lines = false, domain_boundary = false;
  double line_width_px = 2;
  Rgb major_color{0.8, 0.05, 0.05}, minor_color{0.05, 0.15, 0.8},
      refinement_color{0.35, 0.35, 0.35};
  bool degenerate_points = true;
  double point_radius_px = 5;
  Rgb wedge_color{1, 0.75, 0}, trisector_color{0, 0.6, 0.2};
  bool boundary_points = false;
  double boundary_point_radius_px = 1.5;
  Rgb boundary_point_color{0.1, 0.1, 0.1};
  bool hanging_nodes = false;
  double hanging_node_radius_px = 6;
  Rgb hanging_node_color{0.85, 0.05, 0.6};
};

// The indexed marks of a segmentation and its cells for `layer`: computed state, which the
// pipeline's prepared scene holds (layer.h's PreparedLayer), never the scene description.
std::shared_ptr<const TopologyGeometry> prepare_topology(const TopologyLayer& layer,
                                                         const Segmentation& seg,
                                                         const CellGeometry& cells);

// Transparent without marks (no geometry, or none near p).
Rgba shade(const TopologyLayer& layer, const TopologyGeometry* marks, const ShadingPoint& p);

// Reads the keys of the table above (\"type\" and the common keys are layer.h's).
void read_params(JsonReader& r, TopologyLayer& layer, const LayerReadContext& context);

}  // namespace tl
