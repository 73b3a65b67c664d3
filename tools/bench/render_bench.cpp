// render_bench — primary-ray throughput of raw Embree against tensorloom's full render.
//
//   build/tools/bench/render_bench [size=2048] [resolution=257]
//
// The scene is prepared by the pipeline stage exactly as `tensorloom render` prepares it
// (prepare_scene, no cache), from a description like the default scene's: the two-point load,
// framed from above by the orthographic camera, at size² pixels:
//   (a) raw Embree: rtcIntersect16 over 4 × 4 pixel packets, no shading (the best the hardware
//       does), and rtcIntersect1 per ray for reference;
//   (b) tensorloom's render at 1 spp with all data channels and the default scene's layers (τ_R
//   colour
//       and stripes), film bands discarded (no file);
// each with 1 and 2 threads, best of three; prints Mrays/s and the ratio b/a.
#include <embree3/rtcore.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <fmt/core.h>
#include <chrono>
#include <string>

#include "common/bench_args.h"
#include "pipeline/prepared_scene.h"
#include "render/fp_mode.h"

namespace {

using namespace tl;
using Clock = std::chrono::steady_clock;

template <typename F>
double best_of_three(F f) {
  double best = 1e300;
  for (int i = 0; i < 3; ++i) {
    const auto t0 = Clock::now();
    f();
    best = std::min(best, std::chrono::duration<double>(Clock::now() - t0).count());
  }
  return best;
}

// Raw primary rays, one TBB task per 64-row strip; returns the number of hits (so the work
// cannot be optimized away).
long long raw_embree(RTCScene scene, const Camera& cam, int size, bool packets) {
  std::atomic<long long> hits{0};
  tbb::parallel_for(0, (size + 63) / 64, [&](int strip) {
    set_render_fp_mode();
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    long long local = 0;
    for (int by = strip * 64; by < std::min(size, strip * 64 + 64); by += 4)
      for (int bx = 0; bx < size; bx += 4) {
        if (packets) {
          alignas(64) RTCRayHit16 rh;
          alignas(64) int valid[16];
          for (int i = 0; i < 16; ++i) {
            const Ray r = cam.generate(bx + i % 4 + 0.5, by + i / 4 + 0.5).ray;
            valid[i] = -1;
            rh.ray.org_x[i] = float(r.origin.x), rh.ray.org_y[i] = float(r.origin.y);
            rh.ray.org_z[i] = float(r.origin.z);
            rh.ray.dir_x[i] = float(r.direction.x), rh.ray.dir_y[i] = float(r.direction.y);
            rh.ray.dir_z[i] = float(r.direction.z);
            rh.ray.tnear[i] = 0, rh.ray.tfar[i] = 1e30f, rh.ray.time[i] = 0;
            rh.ray.mask[i] = ~0u, rh.ray.flags[i] = 0, rh.ray.id[i] = unsigned(i);
            rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
          }
          rtcIntersect16(valid, scene, &ctx, &rh);
          for (int i = 0; i < 16; ++i) local += rh.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID;
        } else {
          for (int i = 0; i < 16; ++i) {
            const Ray r = cam.generate(bx + i % 4 + 0.5, by + i / 4 + 0.5).ray;
            RTCRayHit rh{};
            rh.ray.org_x = float(r.origin.x), rh.ray.org_y = float(r.origin.y);
            rh.ray.org_z = float(r.origin.z);
            rh.ray.dir_x = float(r.direction.x), rh.ray.dir_y = float(r.direction.y);
            rh.ray.dir_z = float(r.direction.z);
            rh.ray.tfar = 1e30f, rh.ray.mask = ~0u;
            rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
            rtcIntersect1(scene, &ctx, &rh);
            local += rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
          }
        }
      }
    hits += local;
  });
  return hits.load();
}

}  // namespace

int main(int argc, char** argv) {
  const BenchArgs args(argc, argv, "render_bench [size=2048] [resolution=257]",
                       "raw Embree primary rays against the full render of the default layers");
  const int size = args.integer(1, 2048, 16, 65536);
  SceneDesc desc;
  desc.field.builtin.resolution = args.text(2, "257");
  desc.film.width = desc.film.height = size;
  desc.film.spp = 1;
  // The default scene's layers (scenes/default.json): τ_R through the blue-red map under
  // stripes along the major field.
  Layer tau_r;
  ScalarColorLayer colour;
  colour.scalar = Scalar::kTauR;
  colour.map = ColorMap::kBlueRed;
  tau_r.kind = colour;
  StripeLayer stripes;
  stripes.background = {0, 0, 0, 0};
  Layer striped;
  striped.kind = stripes;
  desc.layers = {tau_r, striped};
  PipelineOptions options;
  options.use_cache = false;
  const std::unique_ptr<PreparedScene> prepared = prepare_scene(desc, options);
  const EmbreeScene& scene = *prepared->embree;
  const Camera& camera = prepared->camera;
  const RenderInputs inputs = prepared->inputs();
  const RenderSettings settings = prepared->settings;
  fmt::print("render_bench: {} cells, {} triangles, {}x{} pixels, orthographic, 1 spp\n",
             prepared->stages.cells.cells.size(), scene.triangle_count(), size, size);
  const double rays = double(size) * size;
  double first[3] = {0, 0, 0};
  for (int threads : {1, 2}) {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    tbb::task_arena arena(threads);
    double t_packet = 0, t_single = 0, t_full = 0;
    arena.execute([&] {
      ScopedFpMode fp;
      t_packet = best_of_three([&] { raw_embree(scene.handle(), camera, size, true); });
      t_single = best_of_three([&] { raw_embree(scene.handle(), camera, size, false); });
      t_full = best_of_three([&] { render(inputs, settings, [](const FilmBand&) {}); });
    });
    const double a = rays / t_packet / 1e6, s = rays / t_single / 1e6, f = rays / t_full / 1e6;
    fmt::print(
        "  {} thread{}: (a) raw rtcIntersect16 {:6.1f} Mrays/s, rtcIntersect1 {:6.1f}; "
        "(b) full render {:6.1f} Mrays/s; b/a = {:.2f}\n",
        threads, threads > 1 ? "s" : " ", a, s, f, f / a);
    if (threads == 1)
      first[0] = a, first[1] = s, first[2] = f;
    else
      fmt::print(
          "  2 threads / 1 thread: raw packets {:.2f}x, rtcIntersect1 {:.2f}x, full render "
          "{:.2f}x\n",
          a / first[0], s / first[1], f / first[2]);
  }
  return 0;
}
