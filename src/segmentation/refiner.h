// refiner.h — internal to src/segmentation/: refinement of the planar map's cells (steps 3 and
// 4 of segmentation.h): split a cell by a tensorline seeded inside it while its scalars vary
// more than the accuracy allows (or it is too large or too elongated), then merge neighbours
// separated only by refinement edges whose union still meets the criteria.
//
//   Refiner refiner(field, source, params, topology, seg.lines, map, seg.stats, say);
//   refiner.split_until_stable();
//   refiner.merge_until_stable();
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "segmentation/planar_map.h"
#include "segmentation/segmentation.h"
#include "topology/eigen_field.h"
#include "topology/topology_graph.h"

namespace tl {

// What refinement needs to know of a face.
struct FaceStats {
  double width = 0;                // mean width, 2·area / perimeter
  std::vector<uint32_t> vertices;  // mesh vertices strictly inside
  std::vector<double> min, max;    // per scalar, over the vertices and boundary samples
  Vec2 centroid{0, 0};
};

class Refiner {
 public:
  Refiner(const TensorField2& field, const MeshTensorSource& source,
          const SegmentationParams& params, const TopologyGraph& topo, std::vector<SegLine>& lines,
          PlanarMap& map, SegmentationStats& stats, std::function<void(const std::string&)> say);
  ~Refiner();

  void split_until_stable();
  void merge_until_stable();
  std::vector<FaceStats> face_stats(const MapSnapshot& snap);
  const std::set<uint32_t>& refused_seeds() const;  // vertices a split was refused from
  double min_area() const;
  double min_width() const;

 private:
  class Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tl
