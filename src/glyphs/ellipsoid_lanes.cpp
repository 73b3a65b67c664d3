#include "glyphs/ellipsoid_lanes.h"

#include "shading/lanes.h"

namespace tl {

void intersect(const EllipsoidFrame& f, EllipsoidRays& rays, EllipsoidRayHits& hits) {
  if (rays.count <= 0) return;
  for (LaneDoubles* a :
       {&rays.ox, &rays.oy, &rays.oz, &rays.dx, &rays.dy, &rays.dz, &rays.t_min, &rays.t_max})
    for (int i = rays.count; i < kBatchLanes; ++i) (*a)[static_cast<std::size_t>(i)] = (*a)[0];
  const Ellipsoid& e = *f.glyph;
  const Lanes dx = load(rays.dx), dy = load(rays.dy), dz = load(rays.dz);
  // rel = origin − centre, then o′ and d′ in the unit sphere's space (ellipsoid.cpp's order).
  const Lanes rx = load(rays.ox) - e.centre.x, ry = load(rays.oy) - e.centre.y,
              rz = load(rays.oz) - e.centre.z;
  Lanes o[3], d[3];
  for (int k = 0; k < 3; ++k) {
    const Vec3& a = e.axis[k];
    o[k] = (a.x * rx + a.y * ry + a.z * rz) * f.inv_radius[k];
    d[k] = (a.x * dx + a.y * dy + a.z * dz) * f.inv_radius[k];
  }
  const Lanes qa = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
  const Lanes qb = 2.0 * (o[0] * d[0] + o[1] * d[1] + o[2] * d[2]);
  const Lanes qc = o[0] * o[0] + o[1] * o[1] + o[2] * o[2] - 1.0;
  const Lanes disc = qb * qb - 4.0 * qa * qc;
  LaneMask hit = qa > 0.0 && !(disc < 0.0);
  const Lanes q = -0.5 * (qb + stdx::copysign(stdx::sqrt(disc), qb));
  const Lanes t0 = q / qa, t1 = select(q != 0.0, qc / q, t0);
  const LaneMask swap = t0 > t1;
  const Lanes near = select(swap, t1, t0), far = select(swap, t0, t1);
  const Lanes t_min = load(rays.t_min), t_max = load(rays.t_max);
  const LaneMask near_in = near > t_min && near<t_max, far_in = far> t_min && far < t_max;
  hit = hit && (near_in || far_in);
  const Lanes t = select(near_in, near, far);
  // The normal R·D⁻²·Rᵀ·(p − c), summed from zero as ellipsoid.cpp does, then normalized.
  const Lanes px = rx + t * dx, py = ry + t * dy, pz = rz + t * dz;
  Lanes nx(0.0), ny(0.0), nz(0.0);
  for (int k = 0; k < 3; ++k) {
    const Vec3& a = e.axis[k];
    const Lanes s = (a.x * px + a.y * py + a.z * pz) * f.inv_radius[k] * f.inv_radius[k];
    nx = nx + s * a.x, ny = ny + s * a.y, nz = nz + s * a.z;
  }
  const Lanes inv_length = 1.0 / stdx::sqrt(nx * nx + ny * ny + nz * nz);
  store(t, hits.t);
  store(inv_length * nx, hits.nx), store(inv_length * ny, hits.ny), store(inv_length * nz, hits.nz);
  for (int i = 0; i < kBatchLanes; ++i) hits.hit[static_cast<std::size_t>(i)] = hit[i];
}

}  // namespace tl
