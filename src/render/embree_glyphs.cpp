#include "render/embree_glyphs.h"

#include <embree3/rtcore_ray.h>

#include "glyphs/ellipsoid_lanes.h"

namespace tl {
namespace {

const EllipsoidFrame& frame_of(void* user, unsigned prim) {
  return (*static_cast<const std::vector<EllipsoidFrame>*>(user))[prim];
}

void bounds(const RTCBoundsFunctionArguments* args) {
  const Ellipsoid& e = *frame_of(args->geometryUserPtr, args->primID).glyph;
  const Vec3 h = half_extent(e);
  RTCBounds* b = args->bounds_o;
  // Widened by a float ulp or so, so that rounding to float never cuts the surface.
  const auto lo = [](double v) { return static_cast<float>(v - 1e-6 * (1 + std::abs(v))); };
  const auto hi = [](double v) { return static_cast<float>(v + 1e-6 * (1 + std::abs(v))); };
  b->lower_x = lo(e.centre.x - h.x), b->lower_y = lo(e.centre.y - h.y);
  b->lower_z = lo(e.centre.z - h.z);
  b->upper_x = hi(e.centre.x + h.x), b->upper_y = hi(e.centre.y + h.y);
  b->upper_z = hi(e.centre.z + h.z);
}

// The valid rays of a packet (args->valid[i] == −1), up to 16 at a time, through the vector test
// of ellipsoid_lanes.h (the same bits per ray as the scalar one); `found(lane, hits, j)` gets
// packet lane `lane`, whose result is slot j of `hits`. Superquadrics ray by ray.
template <typename Found>
void intersect_valid_rays(const EllipsoidFrame& e, const int* valid, RTCRayN* ray, unsigned n,
                          Found&& found) {
  if (e.glyph->superquadric_alpha > 0) {
    for (unsigned i = 0; i < n; ++i) {
      if (valid[i] != -1) continue;
      const Vec3 o{RTCRayN_org_x(ray, n, i), RTCRayN_org_y(ray, n, i), RTCRayN_org_z(ray, n, i)};
      const Vec3 d{RTCRayN_dir_x(ray, n, i), RTCRayN_dir_y(ray, n, i), RTCRayN_dir_z(ray, n, i)};
      EllipsoidHit h;
      if (!intersect(e, o, d, RTCRayN_tnear(ray, n, i), RTCRayN_tfar(ray, n, i), h)) continue;
      EllipsoidRayHits one;
      one.t[0] = h.t, one.nx[0] = h.normal.x, one.ny[0] = h.normal.y, one.nz[0] = h.normal.z;
      found(i, one, 0);
    }
    return;
  }
  EllipsoidRays rays;
  EllipsoidRayHits hits;
  unsigned lanes[kBatchLanes];
  const auto flush = [&] {
    intersect(e, rays, hits);
    for (int j = 0; j < rays.count; ++j)
      if (hits.hit[static_cast<std::size_t>(j)]) found(lanes[j], hits, static_cast<std::size_t>(j));
    rays.count = 0;
  };
  for (unsigned i = 0; i < n; ++i) {
    if (valid[i] != -1) continue;
    const auto j = static_cast<std::size_t>(rays.count);
    lanes[j] = i;
    rays.ox[j] = RTCRayN_org_x(ray, n, i), rays.oy[j] = RTCRayN_org_y(ray, n, i);
    rays.oz[j] = RTCRayN_org_z(ray, n, i);
    rays.dx[j] = RTCRayN_dir_x(ray, n, i), rays.dy[j] = RTCRayN_dir_y(ray, n, i);
    rays.dz[j] = RTCRayN_dir_z(ray, n, i);
    rays.t_min[j] = RTCRayN_tnear(ray, n, i), rays.t_max[j] = RTCRayN_tfar(ray, n, i);
    if (++rays.count == kBatchLanes) flush();
  }
  if (rays.count > 0) flush();
}

// Where ray i of the packet meets the surface at t.
Vec3 hit_point(RTCRayN* ray, unsigned n, unsigned i, double t) {
  return {RTCRayN_org_x(ray, n, i) + t * RTCRayN_dir_x(ray, n, i),
          RTCRayN_org_y(ray, n, i) + t * RTCRayN_dir_y(ray, n, i),
          RTCRayN_org_z(ray, n, i) + t * RTCRayN_dir_z(ray, n, i)};
}

void intersect_n(const RTCIntersectFunctionNArguments* args) {
  const EllipsoidFrame& e = frame_of(args->geometryUserPtr, args->primID);
  RTCRayN* ray = RTCRayHitN_RayN(args->rayhit, args->N);
  RTCHitN* hit = RTCRayHitN_HitN(args->rayhit, args->N);
  const unsigned n = args->N;
  intersect_valid_rays(e, args->valid, ray, n,
                       [&](unsigned i, const EllipsoidRayHits& h, std::size_t j) {
                         if (!inside_clip(e, hit_point(ray, n, i, h.t[j]))) return;
                         RTCRayN_tfar(ray, n, i) = static_cast<float>(h.t[j]);
                         RTCHitN_Ng_x(hit, n, i) = static_cast<float>(h.nx[j]);
                         RTCHitN_Ng_y(hit, n, i) = static_cast<float>(h.ny[j]);
                         RTCHitN_Ng_z(hit, n, i) = static_cast<float>(h.nz[j]);
                         RTCHitN_u(hit, n, i) = 0;
                         RTCHitN_v(hit, n, i) = 0;
                         RTCHitN_primID(hit, n, i) = args->primID;
                         RTCHitN_geomID(hit, n, i) = args->geomID;
                         RTCHitN_instID(hit, n, i, 0) = args->context->instID[0];
                       });
}

void occluded_n(const RTCOccludedFunctionNArguments* args) {
  const EllipsoidFrame& e = frame_of(args->geometryUserPtr, args->primID);
  RTCRayN* ray = args->ray;
  const unsigned n = args->N;
  intersect_valid_rays(
      e, args->valid, ray, n, [&](unsigned i, const EllipsoidRayHits& h, std::size_t j) {
        if (!inside_clip(e, hit_point(ray, n, i, h.t[j]))) return;
        RTCRayN_tfar(ray, n, i) = -std::numeric_limits<float>::infinity();  // occluded
      });
}

}  // namespace

void attach_glyphs(RTCDevice device, RTCScene scene, const std::vector<EllipsoidFrame>& frames,
                   unsigned geometry_id, unsigned mask) {
  RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_USER);
  rtcSetGeometryUserPrimitiveCount(g, static_cast<unsigned>(frames.size()));
  rtcSetGeometryUserData(g, const_cast<std::vector<EllipsoidFrame>*>(&frames));
  rtcSetGeometryBoundsFunction(g, bounds, nullptr);
  rtcSetGeometryIntersectFunction(g, intersect_n);
  rtcSetGeometryOccludedFunction(g, occluded_n);
  rtcSetGeometryMask(g, mask);
  rtcCommitGeometry(g);
  rtcAttachGeometryByID(scene, g, geometry_id);
  rtcReleaseGeometry(g);
}

}  // namespace tl
