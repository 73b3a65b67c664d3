#include "render/renderer.h"

#include <tbb/parallel_for.h>
#include <tbb/parallel_pipeline.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <memory>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>

#include "core/exact_divisor.h"
#include "core/interrupt.h"
#include "render/field_records.h"
#include "render/fp_mode.h"
#include "render/sampler.h"
#include "shading/frequency.h"

namespace tl {
namespace {

constexpr int kBlock = 4;  // packets are 4 × 4 pixels
constexpr int kLanes = kBlock * kBlock;

struct Hit {
  bool valid = false;
  unsigned geom = 0;
  uint32_t prim = 0;
  float u = 0, v = 0, t = 0;
  float nx = 0, ny = 0, nz = 0;  // Embree's geometric normal (glyphs set it unit length)
};

// Traces up to 16 rays; `active[i]` false leaves lane i missed.
void trace(RTCScene scene, Tracer tracer, const RayWithDifferentials* rays, const bool* active,
           Hit* hits) {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  if (tracer == Tracer::kSingle) {
    for (int i = 0; i < kLanes; ++i) {
      hits[i] = {};
      if (!active[i]) continue;
      RTCRayHit rh{};
      const Ray& r = rays[i].ray;
      rh.ray.org_x = static_cast<float>(r.origin.x);
      rh.ray.org_y = static_cast<float>(r.origin.y);
      rh.ray.org_z = static_cast<float>(r.origin.z);
      rh.ray.dir_x = static_cast<float>(r.direction.x);
      rh.ray.dir_y = static_cast<float>(r.direction.y);
      rh.ray.dir_z = static_cast<float>(r.direction.z);
      rh.ray.tnear = 0;
      rh.ray.tfar = std::numeric_limits<float>::infinity();
      rh.ray.mask = 0xFFFFFFFFu;
      rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
      rtcIntersect1(scene, &context, &rh);
      if (rh.hit.geomID != RTC_INVALID_GEOMETRY_ID)
        hits[i] = {true,        rh.hit.geomID, rh.hit.primID, rh.hit.u,   rh.hit.v,
                   rh.ray.tfar, rh.hit.Ng_x,   rh.hit.Ng_y,   rh.hit.Ng_z};
    }
    return;
  }
  alignas(64) RTCRayHit16 rh;
  alignas(64) int valid[kLanes];
  for (int i = 0; i < kLanes; ++i) {
    const Ray& r = rays[i].ray;
    valid[i] = active[i] ? -1 : 0;
    rh.ray.org_x[i] = static_cast<float>(r.origin.x);
    rh.ray.org_y[i] = static_cast<float>(r.origin.y);
    rh.ray.org_z[i] = static_cast<float>(r.origin.z);
    rh.ray.dir_x[i] = static_cast<float>(r.direction.x);
    rh.ray.dir_y[i] = static_cast<float>(r.direction.y);
    rh.ray.dir_z[i] = static_cast<float>(r.direction.z);
    rh.ray.tnear[i] = 0;
    rh.ray.tfar[i] = std::numeric_limits<float>::infinity();
    rh.ray.time[i] = 0;
    rh.ray.mask[i] = 0xFFFFFFFFu;
    rh.ray.id[i] = static_cast<unsigned>(i);
    rh.ray.flags[i] = 0;
    rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
  }
  rtcIntersect16(valid, scene, &context, &rh);
  for (int i = 0; i < kLanes; ++i) {
    hits[i] = {};
    if (active[i] && rh.hit.geomID[i] != RTC_INVALID_GEOMETRY_ID)
      hits[i] = {true,           rh.hit.geomID[i], rh.hit.primID[i], rh.hit.u[i],   rh.hit.v[i],
                 rh.ray.tfar[i], rh.hit.Ng_x[i],   rh.hit.Ng_y[i],   rh.hit.Ng_z[i]};
  }
}

// What consecutive samples of a tile share, kept to save work, never to change an answer: the
// field triangle of each lane's last sample (PointLocator::locate's hint: a lane's samples lie
// within one pixel, its first in a packet a few pixels from its last in the packet before) and the
// (s, t) Jacobian of the last cell triangle hit (st_jacobian: the same bits as computing it again).
struct TileMemo {
  std::array<uint32_t, kLanes> field_hint;
  // Each hint's triangle's record (field_records.h), made when the lane entered it.
  std::array<FieldRecord, kLanes> field_record;
  uint32_t jacobian_prim = UINT32_MAX;
  StJacobian jacobian;
  // Where the (s, t) rates are computed (cell_rates_read, or everywhere for data channels
  // with η): 12 % of a glyph scene's samples whose plane is only coloured, 6 % of a poster's.
  // Where not, they stay 0.
  CellRates cell_rates = CellRates::kEverywhere;
  // Whether plane hits need their ray differentials at all (the rates, pixel_world, the phases'
  // derivatives): not for colour layers alone in a colour-only render (pixel_size_read).
  bool differentials = true;
  TileMemo() { field_hint.fill(UINT32_MAX); }
  // The lane a pixel to the left (or, in the packet's first column, above) of `lane`, gathered
  // before it; lane 0's is lane 3 of the packet to the left, whose hint lane 3 still holds.
  static std::size_t neighbour_of(int lane) {
    return static_cast<std::size_t>(lane == 0 ? 3 : lane % kBlock != 0 ? lane - 1 : lane - kBlock);
  }
};

// The global phases at the hit, in periods, and their derivatives per pixel (the phase's
// gradient at the hit times dp/dx, dp/dy), into slot j of the batch.
void gather_phases(const RenderInputs& in, const FieldRecord& record, const PointLocation& at,
                   Vec3 dpdx, Vec3 dpdy, const ExactDivisor& scale, ShadingBatch& b,
                   std::size_t j) {
  const Vec2 px{scale.divide(dpdx.x), scale.divide(dpdx.y)},
      py{scale.divide(dpdy.x), scale.divide(dpdy.y)};
  constexpr double kPerPeriod = 1 / (2 * std::numbers::pi);
  // The phase in periods at the hit and its derivatives per pixel. Phases cut alike (as both
  // are where their layers ask one period) share one location on the phase mesh.
  // (A plain local, not an optional: copying one went through the stack as 8-byte stores read
  // back as 16-byte loads, a fifth of the gather's own time.)
  const int first_subdivision = (in.phase_minor ? in.phase_minor : in.phase_major)->subdivision;
  SolvedPoint solved = locate_solved_point(first_subdivision, at.triangle, at.bary);
  const auto sample = [&](const StripePhase& phase, double& value, double& d_dx, double& d_dy) {
    if (solved.subdivision != phase.subdivision)
      solved = locate_solved_point(phase.subdivision, at.triangle, at.bary);
    const PhaseSample s = sample_phase(phase, solved, record.grad_w1, record.grad_w2);
    value = kPerPeriod * s.phase;
    d_dx = kPerPeriod * dot(s.gradient, px);
    d_dy = kPerPeriod * dot(s.gradient, py);
  };
  if (in.phase_minor) {
    b.has_phase_minor[j] = true;
    b.reference_minor[j] = in.phase_minor->eq5_reference();
    sample(*in.phase_minor, b.phase_minor[j], b.pds_dx[j], b.pds_dy[j]);
  }
  if (in.phase_major) {
    b.has_phase_major[j] = true;
    b.reference_major[j] = in.phase_major->eq5_reference();
    sample(*in.phase_major, b.phase_major[j], b.pdt_dx[j], b.pdt_dy[j]);
  }
}

// The gather stage of the wavefront: what the scene, the field and the ray differentials give a
// plane hit of packet lane `lane`, into slot j of the batch (every member of the slot written).
// The derivatives are rescaled from the sample's footprint (`scale` of a pixel) to a whole pixel.
// `first_of_packet`: the packet's first sample of its pixels (the field hint comes from the lane
// a pixel away, not from the lane's own last sample, a packet away).
void gather_plane_hit(const RenderInputs& in, const RayWithDifferentials& rays, const Hit& hit,
                      const ExactDivisor& scale, bool first_of_packet, int lane, TileMemo& memo,
                      ShadingBatch& b, std::size_t j) {
  const SurfaceHit s = in.scene.surface(hit.prim, hit.u, hit.v);
  const CellMesh& cell = in.scene.cells().cells[s.cell_index];
  b.x[j] = s.position.x, b.y[j] = s.position.y;
  b.cell[j] = cell.cell;
  b.cls[j] = cell.cls;
  b.parameterization[j] = cell.parameterization;
  b.s[j] = s.st.x, b.t[j] = s.st.y;
  // One point location serves the tensor and the global phases. The hint: the lane's last
  // triangle (its pixel's previous sample), but for a packet's first sample the one just found
  // a pixel to the left or above (the lane's own last one is a packet, 4 pixels, away).
  auto& hint = memo.field_hint[static_cast<std::size_t>(lane)];
  FieldRecord& record = memo.field_record[static_cast<std::size_t>(lane)];
  if (first_of_packet && memo.field_hint[memo.neighbour_of(lane)] != hint) {
    // Made again, not copied: the neighbour's record was just written, and a copy by wide
    // loads would stall on those stores.
    hint = memo.field_hint[memo.neighbour_of(lane)];
    if (hint < in.field.mesh.triangles.size()) record = field_record(in.field, hint);
  }
  const std::optional<PointLocation> at = locate(in.field, in.locator, s.position, hint, record);
  const SymTensor2 tensor =
      at ? tensor_at(record, at->bary) : in.scene.vertex_tensor(hit.prim, hit.u, hit.v);
  b.txx[j] = tensor.xx, b.txy[j] = tensor.xy, b.tyy[j] = tensor.yy;
  Vec3 dpdx, dpdy;
  SurfaceDerivatives per_pixel;
  double pixel_world = 0;
  const Vec3 hit_point{s.position.x, s.position.y, 0};
  if (memo.differentials && hit_differentials(rays, hit_point, {0, 0, 1}, dpdx, dpdy)) {
    if (memo.cell_rates == CellRates::kEverywhere ||
        (memo.cell_rates == CellRates::kWhereNoPhase && !at)) {
      if (memo.jacobian_prim != hit.prim) {
        memo.jacobian = st_jacobian(in.scene.triangle_st(hit.prim));
        memo.jacobian_prim = hit.prim;
      }
      const SurfaceDerivatives d = st_derivatives(memo.jacobian, dpdx, dpdy);
      per_pixel = {scale.divide(d.ds_dx), scale.divide(d.ds_dy), scale.divide(d.dt_dx),
                   scale.divide(d.dt_dy)};
    }
    pixel_world = scale.divide(std::sqrt(0.5 * (dot(dpdx, dpdx) + dot(dpdy, dpdy))));
  }
  b.ds_dx[j] = per_pixel.ds_dx, b.ds_dy[j] = per_pixel.ds_dy;
  b.dt_dx[j] = per_pixel.dt_dx, b.dt_dy[j] = per_pixel.dt_dy;
  b.pixel_world[j] = pixel_world;
  b.has_phase_minor[j] = b.has_phase_major[j] = false;
  b.reference_minor[j] = b.reference_major[j] = 0;
  b.phase_minor[j] = b.phase_major[j] = 0;
  b.pds_dx[j] = b.pds_dy[j] = b.pdt_dx[j] = b.pdt_dy[j] = 0;
  if (at && (in.phase_major || in.phase_minor))
    gather_phases(in, record, *at, dpdx, dpdy, scale, b, j);
}

// Gathers the plane hits of `lanes` (packet lanes, n of them) into `b` and analyses them.
void gather_plane_batch(const RenderInputs& in, const RayWithDifferentials* rays, const Hit* hits,
                        const int* lanes, int n, const ExactDivisor& footprint,
                        bool first_of_packet, TileMemo& memo, ShadingBatch& b) {
  b.count = n;
  b.footprint = footprint.divisor;
  constexpr double kPerPeriod = 1 / (2 * std::numbers::pi);
  b.phase_rate[0] = in.phase_minor ? kPerPeriod * in.phase_minor->frequency : 0;
  b.phase_rate[1] = in.phase_major ? kPerPeriod * in.phase_major->frequency : 0;
  for (int j = 0; j < n; ++j)
    gather_plane_hit(in, rays[lanes[j]], hits[lanes[j]], footprint, first_of_packet, lanes[j], memo,
                     b, static_cast<std::size_t>(j));
  pad_and_analyse(b, in.relative_shear_constant);
}

// The data channels of sample j of the batch (a plane hit).
void fill_data(const RenderInputs& in, const ShadingBatch& b, int j,
               const RayWithDifferentials& rays, const Hit& hit, FilmPixel& px) {
  const auto i = static_cast<std::size_t>(j);
  px.cell_id = b.cell[i];
  px.tau_r = static_cast<float>(b.tau_r[i]);
  px.tau = static_cast<float>(b.tau[i]);
  px.lambda1 = static_cast<float>(b.lambda1[i]);
  px.lambda2 = static_cast<float>(b.lambda2[i]);
  px.s = static_cast<float>(b.s[i]);
  px.t = static_cast<float>(b.t[i]);
  px.eta_s = static_cast<float>(b.eta_s[i]);  // Eq. 3 of the cell's (s, t)
  px.eta_t = static_cast<float>(b.eta_t[i]);
  if (b.has_phase_major[i]) px.phase_major = static_cast<float>(b.phase_major[i]);
  if (b.has_phase_minor[i]) px.phase_minor = static_cast<float>(b.phase_minor[i]);
  px.z = static_cast<float>(in.camera.depth(rays.ray, hit.t));
}

bool is_glyph(const Hit& h) {
  return h.geom == EmbreeScene::kGlyphGeometryId;
}

// The colour of a glyph hit: shaded by its normal, lit by the key light and the headlight.
Rgba glyph_color(const RenderInputs& in, const std::vector<GlyphLook>& looks,
                 const RayWithDifferentials& rays, const Hit& hit) {
  const Vec3 view = -1.0 * normalized(rays.ray.direction);
  return shade_glyph(in.glyph_style, looks[hit.prim], {hit.nx, hit.ny, hit.nz}, view);
}

// Which of up to 16 points of the plane (lanes with `want[i]`) a glyph hides from the key light:
// one packet of shadow rays, as coherent as the samples (the light is directional); the
// reference tracer sends them one by one.
void in_shadow(const RenderInputs& in, Tracer tracer, const Vec2* at, const bool* want,
               bool* shadowed) {
  const Vec3 l = normalized(in.glyph_style.light);
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  alignas(64) RTCRay16 r;
  alignas(64) int valid[kLanes];
  bool any = false;
  for (int i = 0; i < kLanes; ++i) {
    valid[i] = want[i] ? -1 : 0;
    any |= want[i];
    r.org_x[i] = static_cast<float>(at[i].x), r.org_y[i] = static_cast<float>(at[i].y);
    r.org_z[i] = 0;
    r.dir_x[i] = static_cast<float>(l.x), r.dir_y[i] = static_cast<float>(l.y);
    r.dir_z[i] = static_cast<float>(l.z);
    r.tnear[i] = 1e-5f;
    r.tfar[i] = std::numeric_limits<float>::infinity();
    r.time[i] = 0;
    r.mask[i] = EmbreeScene::kGlyphMask;
    r.id[i] = static_cast<unsigned>(i);
    r.flags[i] = 0;
  }
  if (any && tracer == Tracer::kPackets) {
    rtcOccluded16(valid, in.scene.handle(), &context, &r);
  } else if (any) {
    for (int i = 0; i < kLanes; ++i) {
      if (!want[i]) continue;
      RTCRay one{};
      one.org_x = r.org_x[i], one.org_y = r.org_y[i], one.org_z = 0;
      one.dir_x = r.dir_x[i], one.dir_y = r.dir_y[i], one.dir_z = r.dir_z[i];
      one.tnear = r.tnear[i], one.tfar = r.tfar[i], one.mask = r.mask[i];
      rtcOccluded1(in.scene.handle(), &context, &one);
      r.tfar[i] = one.tfar;
    }
  }
  for (int i = 0; i < kLanes; ++i) shadowed[i] = want[i] && r.tfar[i] < 0;
}

// A glyph's data channels: its id and tensor, its cell, its depth.
void fill_glyph_data(const RenderInputs& in, const std::vector<GlyphLook>& looks,
                     const RayWithDifferentials& rays, const Hit& hit, FilmPixel& px) {
  const GlyphLook& look = looks[hit.prim];
  px.glyph_id = hit.prim;
  px.cell_id = in.scene.glyphs()[hit.prim].cell;
  px.tau_r = static_cast<float>(look.invariants.tau_r);
  px.tau = static_cast<float>(look.invariants.tau);
  px.lambda1 = static_cast<float>(look.eigen.lambda1);
  px.lambda2 = static_cast<float>(look.eigen.lambda2);
  px.z = static_cast<float>(in.camera.depth(rays.ray, hit.t));
}

// The pixels of one tile (inside band.rect), packet by packet: a packet is a 4 × 4 block of
// pixels, one lane each; each of its samples is traced as 16 rays, glyph hits and misses are
// shaded lane by lane and the plane hits as one batch (the wavefront), then summed.
class TileRenderer {
 public:
  TileRenderer(const RenderInputs& in, const RenderSettings& rs,
               const std::vector<GlyphLook>& looks, const PixelRect& tile, FilmBand& band)
      : in_(in),
        rs_(rs),
        looks_(looks),
        tile_(tile),
        band_(band),
        scale_(differential_scale_for(rs.spp)),
        footprint_(scale_),
        whole_pixel_(1.0),
        spp_(static_cast<uint32_t>(rs.spp)),
        strata_(pixel_strata(spp_)),
        data_from_sample_(spp_ == 1 && rs.data_channels),
        shadows_(in.glyph_style.shadows && !in.scene.glyphs().empty()) {
    memo_.cell_rates = rs.data_channels ? CellRates::kEverywhere
                                        : cell_rates_read(in.layers, in.phase_minor != nullptr,
                                                          in.phase_major != nullptr);
    // Line art on the plane (cross glyphs) takes its widths in pixels as the layers' lines do.
    memo_.differentials = memo_.cell_rates != CellRates::kNowhere || pixel_size_read(in.layers) ||
                          in.plane_art != nullptr || in.phase_minor != nullptr ||
                          in.phase_major != nullptr;
  }

  void render() {
    const int bx0 = tile_.x0 - tile_.x0 % kBlock, by0 = tile_.y0 - tile_.y0 % kBlock;
    for (int by = by0; by < tile_.y1; by += kBlock)
      for (int bx = bx0; bx < tile_.x1; bx += kBlock) render_packet(bx, by);
  }

 private:
  const RenderInputs& in_;
  const RenderSettings& rs_;
  const std::vector<GlyphLook>& looks_;
  const PixelRect& tile_;
  FilmBand& band_;
  // Divisions by the sample's footprint and (for the data ray) by a whole pixel: powers of two
  // for 1, 4, 16 … spp, so multiplications.
  const double scale_;
  const ExactDivisor footprint_, whole_pixel_;
  const uint32_t spp_;
  const PixelStrata strata_;
  const bool data_from_sample_;  // one sample per pixel: that sample (the centre) gives the data
  const bool shadows_;
  // Scratch of the packet in hand. Declared once per tile, since zeroing them per sample showed
  // in the glyph scene's profile. A lane's colour is set for every sample (only those inside the
  // tile are written out), a plane point read only where a shadow ray is wanted.
  int bx_ = 0, by_ = 0;  // the packet's corner pixel
  RayWithDifferentials rays_[kLanes];
  bool active_[kLanes] = {};
  Hit hits_[kLanes];
  PixelKey keys_[kLanes];
  Rgba sum_[kLanes] = {};
  Rgba c_[kLanes];
  Vec2 plane_point_[kLanes];
  TileMemo memo_;
  ShadingBatch batch_;
  LaneColors colors_;

  void lane_pixel(int lane, int& x, int& y) const {
    x = bx_ + lane % kBlock, y = by_ + lane / kBlock;
  }

  void render_packet(int bx, int by) {
    bx_ = bx, by_ = by;
    for (int i = 0; i < kLanes; ++i) {
      int x, y;
      lane_pixel(i, x, y);
      active_[i] = x < rs_.width && y < rs_.height;
      keys_[i] = pixel_key(x, y, rs_.seed);
      sum_[i] = {};
    }
    for (uint32_t k = 0; k < spp_; ++k) add_sample(k);
    if (spp_ > 1 && rs_.data_channels) trace_data();  // one ray through each pixel's centre
    write_colours();
  }

  // The lanes inside the tile whose ray hit the plane, in lane order, into `lanes` (their
  // count returned); `on_glyph(i, x, y)` for those that hit a glyph.
  template <typename OnGlyph>
  int plane_hit_lanes(int* lanes, const OnGlyph& on_glyph) const {
    int planes = 0;
    for (int i = 0; i < kLanes; ++i) {
      int x, y;
      lane_pixel(i, x, y);
      if (!tile_.contains(x, y) || !hits_[i].valid) continue;
      if (is_glyph(hits_[i]))
        on_glyph(i, x, y);
      else
        lanes[planes++] = i;
    }
    return planes;
  }

  // The data channels of the batch's plane hits, which came from packet lanes `lanes`.
  void fill_plane_data(const int* lanes, int planes) {
    for (int j = 0; j < planes; ++j) {
      const int i = lanes[j];
      int x, y;
      lane_pixel(i, x, y);
      FilmPixel& px = band_.at(x, y);
      fill_data(in_, batch_, j, rays_[i], hits_[i], px);
      const auto jj = static_cast<std::size_t>(j);
      px.trajectory_id =
          trajectory_at(in_.layers, {batch_.x[jj], batch_.y[jj]}, batch_.pixel_world[jj]);
    }
  }

  // Sample k of every lane: traced, shaded (glyphs and misses lane by lane, then all plane hits
  // of the packet as one batch: gather, vector analysis, every layer over all lanes), shadowed
  // and added to the lanes' sums.
  void add_sample(uint32_t k) {
    const SampleStratum stratum = sample_stratum(k, strata_);
    for (int i = 0; i < kLanes; ++i) {
      int x, y;
      lane_pixel(i, x, y);
      const Vec2 f = pixel_sample(x, y, stratum, keys_[i]);
      rays_[i] = in_.camera.generate(f.x, f.y, scale_);
      c_[i] = rs_.background;
    }
    trace(in_.scene.handle(), rs_.tracer, rays_, active_, hits_);
    bool wants_shadow[kLanes] = {}, shadowed[kLanes] = {};
    int lanes[kLanes];
    const int planes = plane_hit_lanes(lanes, [&](int i, int x, int y) {
      c_[i] = glyph_color(in_, looks_, rays_[i], hits_[i]);
      if (data_from_sample_) fill_glyph_data(in_, looks_, rays_[i], hits_[i], band_.at(x, y));
    });
    if (planes > 0) {
      gather_plane_batch(in_, rays_, hits_, lanes, planes, footprint_, k == 0, memo_, batch_);
      shade_layers(in_.layers, batch_, colors_);
      for (int j = 0; j < planes; ++j) {
        const int i = lanes[j];
        const auto jj = static_cast<std::size_t>(j);
        c_[i] = {colors_.r[jj], colors_.g[jj], colors_.b[jj], colors_.a[jj]};
        if (in_.plane_art)
          c_[i] = over(
              shade_line_art(*in_.plane_art, {batch_.x[jj], batch_.y[jj]}, batch_.pixel_world[jj]),
              c_[i]);
        plane_point_[i] = {batch_.x[jj], batch_.y[jj]};
        wants_shadow[i] = shadows_;
      }
      if (data_from_sample_) fill_plane_data(lanes, planes);
    }
    if (shadows_) in_shadow(in_, rs_.tracer, plane_point_, wants_shadow, shadowed);
    for (int i = 0; i < kLanes; ++i) {
      if (shadowed[i]) {
        const double lit = 1 - in_.glyph_style.shadow_strength;
        c_[i].r *= lit, c_[i].g *= lit, c_[i].b *= lit;
      }
      sum_[i].r += c_[i].r, sum_[i].g += c_[i].g, sum_[i].b += c_[i].b, sum_[i].a += c_[i].a;
    }
  }

  // With several samples per pixel the data come from one more ray through each centre.
  void trace_data() {
    for (int i = 0; i < kLanes; ++i) {
      int x, y;
      lane_pixel(i, x, y);
      rays_[i] = in_.camera.generate(x + 0.5, y + 0.5, 1.0);
    }
    trace(in_.scene.handle(), rs_.tracer, rays_, active_, hits_);
    int lanes[kLanes];
    const int planes = plane_hit_lanes(lanes, [&](int i, int x, int y) {
      fill_glyph_data(in_, looks_, rays_[i], hits_[i], band_.at(x, y));
    });
    gather_plane_batch(in_, rays_, hits_, lanes, planes, whole_pixel_, false, memo_, batch_);
    fill_plane_data(lanes, planes);
  }

  void write_colours() {
    for (int i = 0; i < kLanes; ++i) {
      int x, y;
      lane_pixel(i, x, y);
      if (!tile_.contains(x, y)) continue;
      FilmPixel& px = band_.at(x, y);
      const double inv = 1.0 / rs_.spp;
      px.r = static_cast<float>(sum_[i].r * inv);
      px.g = static_cast<float>(sum_[i].g * inv);
      px.b = static_cast<float>(sum_[i].b * inv);
      px.a = static_cast<float>(sum_[i].a * inv);
    }
  }
};

void render_tile(const RenderInputs& in, const RenderSettings& rs,
                 const std::vector<GlyphLook>& looks, const PixelRect& tile, FilmBand& band) {
  if (rs.cancel && rs.cancel->load(std::memory_order_relaxed)) throw Interrupted();
  set_render_fp_mode();
  TileRenderer(in, rs, looks, tile, band).render();
}

void check(const RenderSettings& rs, const PixelRect& w) {
  const auto fail = [](const std::string& what) { throw std::invalid_argument(what); };
  if (rs.width <= 0 || rs.height <= 0) fail("the image size must be positive");
  if (w.x0 < 0 || w.y0 < 0 || w.x1 > rs.width || w.y1 > rs.height || w.width() <= 0 ||
      w.height() <= 0)
    fail("the crop window must be a non-empty part of the image");
  if (rs.spp < 1) fail("samples per pixel must be at least 1");
  if (rs.tile < 1) fail("the tile size must be at least 1");
  if (rs.band_rows < 1) fail("bands must have at least one row");
}

}  // namespace

PixelRect effective_window(const RenderSettings& rs) {
  if (rs.window.width() == 0 && rs.window.height() == 0) return {0, 0, rs.width, rs.height};
  return rs.window;
}

void render(const RenderInputs& in, const RenderSettings& rs, const BandSink& sink,
            const TileProgress& progress) {
  const PixelRect window = effective_window(rs);
  check(rs, window);
  ScopedFpMode fp_mode;
  std::vector<GlyphLook> looks;  // per glyph, once
  looks.reserve(in.scene.glyphs().size());
  for (const Ellipsoid& g : in.scene.glyphs())
    looks.push_back(glyph_look(in.glyph_style, g, in.relative_shear_constant));
  const int bands = (window.height() + rs.band_rows - 1) / rs.band_rows;
  const int tile_cols = (window.width() + rs.tile - 1) / rs.tile;
  int tiles_total = 0;
  for (int b = 0; b < bands; ++b) {
    const int rows = std::min(rs.band_rows, window.height() - b * rs.band_rows);
    tiles_total += tile_cols * ((rows + rs.tile - 1) / rs.tile);
  }
  std::atomic<int> tiles_done{0};
  int next_band = 0;
  // At most kLiveBands bands are in the pipeline at once, and they leave it in order, so band b
  // can use slot b % kLiveBands. The slots are owned here, not by the pipeline's tokens: when
  // the sink throws (a full disk, an interrupt), TBB drops the tokens in flight without
  // destroying them, and a band owned by a token would leak.
  constexpr int kLiveBands = 2;
  std::array<FilmBand, kLiveBands> slots;
  tbb::parallel_pipeline(
      kLiveBands,
      tbb::make_filter<void, int>(tbb::filter_mode::serial_in_order,
                                  [&](tbb::flow_control& fc) {
                                    if (next_band >= bands) fc.stop();
                                    return next_band++;
                                  }) &
          tbb::make_filter<int, FilmBand*>(
              tbb::filter_mode::parallel,
              [&](int b) {
                FilmBand* band = &slots[static_cast<std::size_t>(b % kLiveBands)];
                band->rect = {window.x0, window.y0 + b * rs.band_rows, window.x1,
                              std::min(window.y1, window.y0 + (b + 1) * rs.band_rows)};
                band->pixels.assign(static_cast<std::size_t>(band->rect.width()) *
                                        static_cast<std::size_t>(band->rect.height()),
                                    FilmPixel{});
                const int tile_rows = (band->rect.height() + rs.tile - 1) / rs.tile;
                tbb::parallel_for(0, tile_cols * tile_rows, [&](int k) {
                  const int tx = k % tile_cols, ty = k / tile_cols;
                  const PixelRect tile{band->rect.x0 + tx * rs.tile, band->rect.y0 + ty * rs.tile,
                                       std::min(band->rect.x1, band->rect.x0 + (tx + 1) * rs.tile),
                                       std::min(band->rect.y1, band->rect.y0 + (ty + 1) * rs.tile)};
                  render_tile(in, rs, looks, tile, *band);
                  tiles_done.fetch_add(1, std::memory_order_relaxed);
                });
                return band;
              }) &
          tbb::make_filter<FilmBand*, void>(tbb::filter_mode::serial_in_order, [&](FilmBand* band) {
            sink(*band);
            if (progress) progress(tiles_done.load(), tiles_total);
          }));
}

FilmBand render_window(const RenderInputs& in, const RenderSettings& rs) {
  FilmBand all;
  all.rect = effective_window(rs);
  all.pixels.resize(static_cast<std::size_t>(std::max(0, all.rect.width())) *
                    static_cast<std::size_t>(std::max(0, all.rect.height())));
  render(in, rs, [&](const FilmBand& band) {
    for (int y = band.rect.y0; y < band.rect.y1; ++y)
      std::copy_n(&band.at(band.rect.x0, y), band.rect.width(), &all.at(all.rect.x0, y));
  });
  return all;
}

}  // namespace tl
