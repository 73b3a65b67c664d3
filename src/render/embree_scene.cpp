#include "render/embree_scene.h"

#include "render/embree_glyphs.h"

#include <stdexcept>
#include <string>

namespace tl {
namespace {

void throw_on_error(RTCDevice device, const char* what) {
  const RTCError e = rtcGetDeviceError(device);
  if (e != RTC_ERROR_NONE)
    throw std::runtime_error(std::string("Embree: ") + what + " failed (error " +
                             std::to_string(static_cast<int>(e)) + ")");
}

}  // namespace

EmbreeScene::EmbreeScene(const CellGeometry& cells, const std::vector<Ellipsoid>* glyphs,
                         const std::vector<std::vector<std::array<Vec2, 2>>>* glyph_clips,
                         EmbreeKernels kernels)
    : cells_(cells), glyphs_(glyphs) {
  static const std::vector<Ellipsoid> kNone;
  if (!glyphs_) glyphs_ = &kNone;
  std::size_t vertex_count = 0;
  for (uint32_t c = 0; c < cells.cells.size(); ++c) {
    const CellMesh& m = cells.cells[c];
    if (m.parameterization == Parameterization::kNone) continue;  // never rendered as garbage
    for (uint32_t t = 0; t < m.triangles.size(); ++t) triangles_.push_back({c, t});
    vertex_count += m.points.size();
  }
  device_ = rtcNewDevice(kernels == EmbreeKernels::kAvx2 ? "max_isa=avx2" : nullptr);
  if (!device_) throw std::runtime_error("Embree: cannot create a device");
  try {
    scene_ = rtcNewScene(device_);
    rtcSetSceneFlags(scene_, RTC_SCENE_FLAG_ROBUST);
    rtcSetSceneBuildQuality(scene_, RTC_BUILD_QUALITY_MEDIUM);
    if (!triangles_.empty()) {
      RTCGeometry g = rtcNewGeometry(device_, RTC_GEOMETRY_TYPE_TRIANGLE);
      auto* vertices = static_cast<float*>(rtcSetNewGeometryBuffer(
          g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), vertex_count));
      auto* indices = static_cast<uint32_t*>(rtcSetNewGeometryBuffer(
          g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(uint32_t), triangles_.size()));
      throw_on_error(device_, "allocating the cell buffers");
      uint32_t base = 0;
      std::size_t k = 0;
      for (const CellMesh& m : cells.cells) {
        if (m.parameterization == Parameterization::kNone) continue;
        for (std::size_t i = 0; i < m.points.size(); ++i) {
          vertices[3 * (base + i)] = static_cast<float>(m.points[i].x);
          vertices[3 * (base + i) + 1] = static_cast<float>(m.points[i].y);
          vertices[3 * (base + i) + 2] = 0.0f;
        }
        for (const auto& tri : m.triangles) {
          for (int j = 0; j < 3; ++j) indices[3 * k + j] = base + tri[j];
          ++k;
        }
        base += static_cast<uint32_t>(m.points.size());
      }
      rtcSetGeometryMask(g, kPlaneMask);
      rtcCommitGeometry(g);
      rtcAttachGeometryByID(scene_, g, kCellGeometryId);
      rtcReleaseGeometry(g);
    }
    if (!glyphs_->empty()) {
      for (std::size_t i = 0; i < glyphs_->size(); ++i) {
        glyph_frames_.push_back(frame_of((*glyphs_)[i]));
        if (glyph_clips && i < glyph_clips->size() && !(*glyph_clips)[i].empty())
          glyph_frames_.back().clip = &(*glyph_clips)[i];
      }
      attach_glyphs(device_, scene_, glyph_frames_, kGlyphGeometryId, kGlyphMask);
    }
    rtcCommitScene(scene_);
    throw_on_error(device_, "building the scene");
  } catch (...) {
    if (scene_) rtcReleaseScene(scene_);
    rtcReleaseDevice(device_);
    throw;
  }
}

EmbreeScene::~EmbreeScene() {
  rtcReleaseScene(scene_);
  rtcReleaseDevice(device_);
}

const CellMesh& EmbreeScene::mesh_of(uint32_t prim_id, std::array<uint32_t, 3>& corners) const {
  const TriangleRef ref = triangles_[prim_id];
  const CellMesh& m = cells_.cells[ref.cell_index];
  corners = m.triangles[ref.triangle];
  return m;
}

SurfaceHit EmbreeScene::surface(uint32_t prim_id, double u, double v) const {
  std::array<uint32_t, 3> tri;
  const CellMesh& m = mesh_of(prim_id, tri);
  // Embree's barycentrics: p = (1 − u − v)·p0 + u·p1 + v·p2.
  const double w[3] = {1 - u - v, u, v};
  SurfaceHit h;
  h.cell_index = triangles_[prim_id].cell_index;
  for (int j = 0; j < 3; ++j) {
    h.position = h.position + w[j] * m.points[tri[j]];
    h.st = h.st + w[j] * m.st[tri[j]];
  }
  return h;
}

TriangleSt EmbreeScene::triangle_st(uint32_t prim_id) const {
  std::array<uint32_t, 3> tri;
  const CellMesh& m = mesh_of(prim_id, tri);
  TriangleSt t;
  for (int j = 0; j < 3; ++j) {
    const Vec2 p = m.points[tri[j]];
    t.p[j] = {p.x, p.y, 0};
    t.st[j] = m.st[tri[j]];
  }
  return t;
}

SymTensor2 EmbreeScene::vertex_tensor(uint32_t prim_id, double u, double v) const {
  std::array<uint32_t, 3> tri;
  const CellMesh& m = mesh_of(prim_id, tri);
  const double w[3] = {1 - u - v, u, v};  // as surface()
  SymTensor2 t;
  for (int j = 0; j < 3; ++j) {
    const SymTensor2& c = m.tensors[tri[j]];
    t.xx += w[j] * c.xx, t.xy += w[j] * c.xy, t.yy += w[j] * c.yy;
  }
  return t;
}

}  // namespace tl
