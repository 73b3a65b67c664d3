// embree_scene.h — the cells as one Embree 3 triangle scene (domain at z = 0), and the
// attributes of a hit (cell, position, (s, t); the triangle for the Jacobian) from its
// primID and barycentrics.
//
//   EmbreeScene scene(cells);          // builds the BVH (RTC_SCENE_FLAG_ROBUST, quality MEDIUM)
//   rtcIntersect1(scene.handle(), &context, &rayhit);
//   SurfaceHit h = scene.surface(rayhit.hit.primID, rayhit.hit.u, rayhit.hit.v);
//
// ROBUST keeps rays from slipping through shared edges; MEDIUM, not HIGH, because HIGH's
// spatial-split builder is not deterministic across thread counts. The geometry ids of later
// layers (glyphs, overlays) follow the cells' id 0. The CellGeometry must outlive the scene.
#pragma once

#include <embree3/rtcore.h>

#include <array>
#include <cstdint>
#include <vector>

#include "cells/cell_geometry.h"
#include "glyphs/ellipsoid.h"
#include "render/ray_differentials.h"
#include "render/render_settings.h"

namespace tl {

struct SurfaceHit {
  uint32_t cell_index = 0;  // into CellGeometry::cells
  Vec2 position;            // in the domain plane
  Vec2 st;
};

class EmbreeScene {
 public:
  static constexpr unsigned kCellGeometryId = 0, kGlyphGeometryId = 1;
  static constexpr unsigned kPlaneMask = 1, kGlyphMask = 2;  // shadow rays see glyphs only

  // `glyphs` (optional) must outlive the scene, like `cells`.
  // `glyph_clips`: per glyph, the region it is cut to (an empty list: none; EllipsoidFrame).
  explicit EmbreeScene(const CellGeometry& cells, const std::vector<Ellipsoid>* glyphs = nullptr,
                       const std::vector<std::vector<std::array<Vec2, 2>>>* glyph_clips = nullptr,
                       EmbreeKernels kernels = EmbreeKernels::kAvx2);
  ~EmbreeScene();
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  RTCScene handle() const { return scene_; }
  SurfaceHit surface(uint32_t prim_id, double u, double v) const;
  // The hit triangle's corners and their (s, t), for the (s, t) Jacobian.
  TriangleSt triangle_st(uint32_t prim_id) const;
  // The tensor interpolated from the cell mesh's vertices: a fallback where the field cannot be
  // located at the hit. Asked for only then, like triangle_st only for a new triangle.
  SymTensor2 vertex_tensor(uint32_t prim_id, double u, double v) const;
  std::size_t triangle_count() const { return triangles_.size(); }
  const CellGeometry& cells() const { return cells_; }
  const std::vector<Ellipsoid>& glyphs() const { return *glyphs_; }

 private:
  struct TriangleRef {
    uint32_t cell_index, triangle;  // CellGeometry::cells[cell_index].triangles[triangle]
  };
  // The cell mesh of Embree primitive `prim_id` and the primitive's three vertex indices in it.
  const CellMesh& mesh_of(uint32_t prim_id, std::array<uint32_t, 3>& corners) const;
  const CellGeometry& cells_;
  const std::vector<Ellipsoid>* glyphs_;
  std::vector<EllipsoidFrame> glyph_frames_;  // one per glyph: the user geometry's data
  std::vector<TriangleRef> triangles_;
  RTCDevice device_ = nullptr;
  RTCScene scene_ = nullptr;
};

}  // namespace tl
