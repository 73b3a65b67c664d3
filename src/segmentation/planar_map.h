// planar_map.h — the planar arrangement of polylines behind the segmentation, behind a
// plain-data interface so that CGAL (exact kernel, -frounding-math, slow to compile) stays in
// one translation unit.
//
// Lines are added as polylines with an id; every arrangement edge remembers the ids of all
// lines running along it (overlapping lines consolidate). `snapshot()` returns the current
// map as chains and faces; faces are addressed by their snapshot index until the next
// change.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "field/vec.h"
#include "segmentation/segmentation.h"

namespace tl {

struct MapFace {
  std::vector<ChainUse> outer;               // counter-clockwise
  std::vector<std::vector<ChainUse>> holes;  // clockwise
  bool inside_domain = false;
  double area = 0;  // outer minus holes
};

struct MapSnapshot {
  std::vector<Chain> chains;
  std::vector<MapFace> faces;  // bounded faces only
  std::vector<std::array<int, 2>>
      chain_faces;  // per chain: faces on its left and right (−1: unbounded)
  std::vector<std::array<int, 2>> chain_degrees;  // per chain: degree of its first and last node
};

class PlanarMap {
 public:
  // `line_origins[id]` says what line `id` is; crossing a boundary line toggles
  // inside/outside when faces are classified.
  explicit PlanarMap(std::vector<LineOrigin> line_origins);
  ~PlanarMap();
  PlanarMap(const PlanarMap&) = delete;
  PlanarMap& operator=(const PlanarMap&) = delete;

  // Adds polylines (consecutive duplicate points are skipped). `line_ids[i]` labels
  // `lines[i]`; ids index the origins given at construction (extendable with add_origin).
  void insert(const std::vector<std::vector<Vec2>>& lines, const std::vector<int>& line_ids);
  int add_origin(LineOrigin origin);

  // Removes every edge that has the same face on both sides (dangling or bridging pieces).
  int prune();

  // Deletes the edges of the given chains of the last snapshot.
  void remove_chains(const std::vector<int>& chains);

  MapSnapshot snapshot();

  // For each point of the last snapshot's world: the face (snapshot index) holding it, or −1
  // when it lies on an edge or vertex, or in no bounded face.
  std::vector<int> locate(const std::vector<Vec2>& points) const;

  // Every edge of the arrangement as a segment, its ends rounded to doubles.
  std::vector<std::array<Vec2, 2>> segments() const;

  std::size_t edge_count() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace tl
