// embree_isa_report — does Embree's kernel choice change what a ray hits? The cells of a scene
// built into one Embree scene per instruction set (the device config "isa=…", the renderer's
// flags: robust, medium quality), one ray per pixel of a size × size grid over the domain's
// bounding box traced down the z axis as rtcIntersect16 packets of 4 × 4 pixels (as the renderer
// traces them), and each set's hits (triangle, distance, barycentrics) compared bit for bit with
// those of Embree's own choice (no config: what film.embree_kernels "native" gets; the renderer
// by default takes at most AVX2, render/render_settings.h). Prints, per set, how many rays hit
// another triangle and how many hit the same one at other bits. docs/determinism.md quotes it.
//
//   build/tools/bench/embree_isa_report scenes/default.json [size=512]
//
// An instruction set the CPU lacks makes rtcNewDevice fail: reported and skipped.
#include <embree3/rtcore.h>
#include <fmt/core.h>

#include <algorithm>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "common/bench_args.h"
#include "pipeline/prepared_scene.h"
#include "scene/scene_file.h"

namespace {

struct Hit {
  unsigned prim = RTC_INVALID_GEOMETRY_ID;
  float t = 0, u = 0, v = 0;
};

// The cells' triangles in one scene of a device made with `config`; null when it cannot be made.
RTCScene build(RTCDevice device, const tl::CellGeometry& cells) {
  RTCScene scene = rtcNewScene(device);
  rtcSetSceneFlags(scene, RTC_SCENE_FLAG_ROBUST);
  rtcSetSceneBuildQuality(scene, RTC_BUILD_QUALITY_MEDIUM);
  std::vector<float> vertices;
  std::vector<unsigned> indices;
  for (const tl::CellMesh& m : cells.cells) {
    if (m.parameterization == tl::Parameterization::kNone) continue;
    const auto base = static_cast<unsigned>(vertices.size() / 3);
    for (const tl::Vec2& p : m.points)
      vertices.insert(vertices.end(), {float(p.x), float(p.y), 0.0f});
    for (const auto& tri : m.triangles)
      for (int j = 0; j < 3; ++j) indices.push_back(base + tri[j]);
  }
  RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
  std::memcpy(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                      3 * sizeof(float), vertices.size() / 3),
              vertices.data(), vertices.size() * sizeof(float));
  std::memcpy(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                      3 * sizeof(unsigned), indices.size() / 3),
              indices.data(), indices.size() * sizeof(unsigned));
  rtcCommitGeometry(g);
  rtcAttachGeometry(scene, g);
  rtcReleaseGeometry(g);
  rtcCommitScene(scene);
  return scene;
}

// One hit per pixel of the grid, traced in 4 × 4 packets.
std::vector<Hit> trace(RTCScene scene, int size, double x0, double y0, double step) {
  std::vector<Hit> hits(static_cast<std::size_t>(size) * size);
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  alignas(64) int valid[16];
  std::fill(valid, valid + 16, -1);
  for (int by = 0; by < size; by += 4)
    for (int bx = 0; bx < size; bx += 4) {
      alignas(64) RTCRayHit16 r{};
      for (int k = 0; k < 16; ++k) {
        const int x = std::min(size - 1, bx + k % 4), y = std::min(size - 1, by + k / 4);
        r.ray.org_x[k] = float(x0 + (x + 0.5) * step),
        r.ray.org_y[k] = float(y0 + (y + 0.5) * step);
        r.ray.org_z[k] = 1, r.ray.dir_z[k] = -1, r.ray.tfar[k] = 2;
        r.ray.mask[k] = ~0u, r.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
      }
      rtcIntersect16(valid, scene, &context, &r);
      for (int k = 0; k < 16; ++k) {
        const int x = bx + k % 4, y = by + k / 4;
        if (x >= size || y >= size) continue;
        Hit& h = hits[static_cast<std::size_t>(y) * size + x];
        if (r.hit.geomID[k] == RTC_INVALID_GEOMETRY_ID) continue;
        h = {r.hit.primID[k], r.ray.tfar[k], r.hit.u[k], r.hit.v[k]};
      }
    }
  return hits;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace tl;
  const BenchArgs args(argc, argv, "embree_isa_report scene.json [size=512]",
                       "rays whose hit differs between Embree's instruction sets");
  const std::string path = args.text(1, "scenes/default.json");
  const int size = args.integer(2, 512, 16, 8192);
  PipelineOptions options;
  options.use_cache = false;
  const auto prepared = prepare_scene(load_scene_file(path), options);
  const CellGeometry& cells = prepared->stages.cells;
  double lo[2] = {1e300, 1e300}, hi[2] = {-1e300, -1e300};
  for (const CellMesh& m : cells.cells)
    for (const Vec2& p : m.points)
      lo[0] = std::min(lo[0], p.x), lo[1] = std::min(lo[1], p.y), hi[0] = std::max(hi[0], p.x),
      hi[1] = std::max(hi[1], p.y);
  const double step = std::max(hi[0] - lo[0], hi[1] - lo[1]) / size;
  std::vector<Hit> first;
  std::string first_isa;
  for (const char* isa : {"", "sse2", "sse4.2", "avx", "avx2", "avx512"}) {
    // "": Embree's own choice (no config: the widest set the CPU has), the baseline.
    RTCDevice device = rtcNewDevice(*isa ? (std::string("isa=") + isa).c_str() : nullptr);
    if (!device || rtcGetDeviceError(device) != RTC_ERROR_NONE) {
      fmt::print("{:<8} not available on this CPU or in this Embree\n", isa);
      if (device) rtcReleaseDevice(device);
      continue;
    }
    RTCScene scene = build(device, cells);
    const std::vector<Hit> hits = trace(scene, size, lo[0], lo[1], step);
    rtcReleaseScene(scene);
    rtcReleaseDevice(device);
    if (first.empty()) {
      first = hits, first_isa = "default";
      fmt::print("{:<8} Embree's own choice, the baseline: {} rays over {}\n", "default",
                 hits.size(), path);
      continue;
    }
    std::size_t other_triangle = 0, other_bits = 0;
    for (std::size_t i = 0; i < hits.size(); ++i) {
      if (hits[i].prim != first[i].prim) {
        ++other_triangle;
      } else if (std::memcmp(&hits[i], &first[i], sizeof(Hit)) != 0) {
        ++other_bits;
      }
    }
    fmt::print("{:<8} against {}: {} rays hit another triangle, {} the same one at other bits\n",
               isa, first_isa, other_triangle, other_bits);
  }
}
