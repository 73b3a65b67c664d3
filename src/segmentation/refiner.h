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
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "segmentation/map_faces.h"
#include "segmentation/planar_map.h"
#include "segmentation/segmentation.h"
#include "topology/eigen_field.h"
#include "topology/tensorline.h"
#include "topology/topology_graph.h"

namespace tl {

// What refinement needs to know of a face.
struct FaceStats {
  double width = 0;                // mean width, 2·area / perimeter
  std::vector<uint32_t> vertices;  // mesh vertices strictly inside
  std::vector<double> min, max;    // per scalar, over the vertices and boundary samples
  Vec2 centroid{0, 0};             // of the vertices
  Vec2 area_centroid{0, 0};        // of the outer boundary polygon
};

// `field` is the scaled field (field_scale.h: scaled_field) and `params` segment_field's copy,
// with Â in its tracer's relative_shear_constant.
class Refiner {
 public:
  Refiner(const TensorField2& field, const MeshTensorSource& source,
          const SegmentationParams& params, const TopologyGraph& topo, std::vector<SegLine>& lines,
          PlanarMap& map, SegmentationStats& stats, std::function<void(const std::string&)> say);

  void split_until_stable();
  void merge_until_stable();
  std::vector<FaceStats> face_stats(const MapSnapshot& snap);
  const std::set<uint32_t>& refused_seeds() const { return refused_seeds_; }
  double min_area() const { return min_area_; }
  double min_width() const { return min_width_; }

 private:
  // Where a face that should split is split: from the mesh vertex `seed` along `field`.
  struct SplitPlan {
    int face = 0;
    uint32_t seed = 0;
    EigenField field = EigenField::kMajor;
  };

  const TensorField2& field_;
  const MeshTensorSource& source_;
  const SegmentationParams& params_;
  const RefineParams& rp_;
  const double shear_constant_;  // Â of the scaled field, as the tracer has it (segment_field)
  std::vector<SegLine>& lines_;
  PlanarMap& map_;
  SegmentationStats& stats_;
  std::function<void(const std::string&)> say_;
  TensorlineTracer tracer_;
  std::vector<std::vector<double>> values_;  // per refinement scalar, per mesh vertex
  std::vector<double> range_;  // per refinement scalar: its range over the field, or λ_ref (1)
  double h_ = 0, min_area_ = 0, min_width_ = 0;
  double separation_ = 0;    // d_sep: the closest a split line may come to a side of its field
  double sliver_width_ = 0;  // narrower cells merge whatever their variation
  std::set<uint32_t> tried_seeds_;    // seeds tried (successfully or not): never reused
  std::set<uint32_t> refused_seeds_;  // seeds whose split line was refused
  std::vector<int> vertex_face_;
  bool located_ = false;
  std::vector<char> relocate_;  // per vertex: its face was split since the last update
  std::vector<std::array<uint32_t, 2>> edges_;  // the mesh's edges, for uncut_regions
  double domain_width_ = 0;                     // the longer side of the bounding box
  double domain_size_ = 0;  // its mean side √(width · height): what spacings are fractions of

  void update_location();
  // The largest variation over the scalars, each as a fraction of its range (or of λ_ref).
  double variation(const std::vector<double>& lo, const std::vector<double>& hi,
                   int* which = nullptr) const;
  std::optional<SplitPlan> plan_split(const MapSnapshot& snap, int face, const FaceStats& s);
  std::vector<Vec2> trace_split(const FaceRegion& region, uint32_t seed, EigenField field) const;
  int count_sides(const MapSnapshot& snap, const std::vector<ChainUse>& loop) const;
  bool union_keeps_shape(const MapSnapshot& snap, int a, int b) const;
  bool union_is_homogeneous(const MapSnapshot& snap, const std::vector<FaceStats>& stats, int a,
                            int b) const;
};

}  // namespace tl
