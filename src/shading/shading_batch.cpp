#include "shading/shading_batch.h"

#include <cmath>

#include "shading/lanes.h"

namespace tl {
namespace {

template <typename T>
void repeat_first(std::array<T, kBatchLanes>& a, int count) {
  for (int i = count; i < kBatchLanes; ++i) a[static_cast<std::size_t>(i)] = a[0];
}

void pad(ShadingBatch& b) {
  const int n = b.count;
  for (LaneDoubles* a : {&b.x,
                         &b.y,
                         &b.s,
                         &b.t,
                         &b.txx,
                         &b.txy,
                         &b.tyy,
                         &b.ds_dx,
                         &b.ds_dy,
                         &b.dt_dx,
                         &b.dt_dy,
                         &b.pixel_world,
                         &b.reference_minor,
                         &b.reference_major,
                         &b.phase_minor,
                         &b.phase_major,
                         &b.pds_dx,
                         &b.pds_dy,
                         &b.pdt_dx,
                         &b.pdt_dy})
    repeat_first(*a, n);
  repeat_first(b.cell, n);
  repeat_first(b.cls, n);
  repeat_first(b.parameterization, n);
  repeat_first(b.has_phase_minor, n);
  repeat_first(b.has_phase_major, n);
}

// eigen_decompose_fast (eigen2.cpp) over all lanes, with its branches as selections.
void analyse_eigen(ShadingBatch& b) {
  const Lanes xx = load(b.txx), xy = load(b.txy), yy = load(b.tyy);
  const Lanes mean = 0.5 * (xx + yy);
  const Lanes alpha = 0.5 * (xx - yy);
  const Lanes& beta = xy;
  const Lanes radius = stdx::sqrt(alpha * alpha + beta * beta);
  store(mean + radius, b.lambda1);
  store(mean - radius, b.lambda2);
  const LaneMask isotropic = radius == 0.0;
  const Lanes c2 = alpha / radius, s2 = beta / radius;
  const Lanes c = stdx::sqrt(0.5 * (1 + c2));                        // alpha ≥ 0
  const Lanes s = stdx::copysign(stdx::sqrt(0.5 * (1 - c2)), beta);  // alpha < 0
  const LaneMask positive = alpha >= 0;
  const Lanes mx = select(positive, c, s2 / (2 * s));
  const Lanes my = select(positive, s2 / (2 * c), s);
  store(select(isotropic, Lanes(1.0), mx), b.major_x);
  store(select(isotropic, Lanes(0.0), my), b.major_y);
  for (int i = 0; i < kBatchLanes; ++i) b.isotropic[static_cast<std::size_t>(i)] = isotropic[i];
}

// compute_invariants (invariants.cpp) and pattern_frequency (surface_derivatives.cpp).
void analyse_invariants_and_rates(ShadingBatch& b, double A) {
  const Lanes l1 = load(b.lambda1), l2 = load(b.lambda2);
  const Lanes tau = stdx::abs(l1 - l2);
  store(tau, b.tau);
  store(tau / stdx::sqrt(l1 * l1 + l2 * l2 + A * A), b.tau_r);
  store(l1 * l2, b.det);
  store(l1 + l2, b.trace);
  const auto rate = [](const LaneDoubles& dx, const LaneDoubles& dy, LaneDoubles& out) {
    const Lanes x = load(dx), y = load(dy);
    store(stdx::sqrt(x * x + y * y), out);
  };
  rate(b.ds_dx, b.ds_dy, b.eta_s);
  rate(b.dt_dx, b.dt_dy, b.eta_t);
  rate(b.pds_dx, b.pds_dy, b.phase_eta_s);
  rate(b.pdt_dx, b.pdt_dy, b.phase_eta_t);
}

}  // namespace

void pad_and_analyse(ShadingBatch& b, double relative_shear_constant) {
  b.has_tanh = false;
  if (b.count <= 0) return;
  pad(b);
  analyse_eigen(b);
  analyse_invariants_and_rates(b, relative_shear_constant);
}

void mapped_eigenvalues(const ShadingBatch& b, const EigenvalueMapping& m, LaneDoubles& f1,
                        LaneDoubles& f2) {
  if (!b.has_tanh || b.tanh_ref != m.lambda_ref) {
    for (std::size_t i = 0; i < static_cast<std::size_t>(b.count); ++i) {
      b.tanh1[i] = std::tanh(b.lambda1[i] / m.lambda_ref);
      b.tanh2[i] = std::tanh(b.lambda2[i] / m.lambda_ref);
    }
    b.tanh_ref = m.lambda_ref;
    b.has_tanh = true;
  }
  store(m.a + m.sigma * load(b.tanh1), f1);
  store(m.a + m.sigma * load(b.tanh2), f2);
}

ShadingPoint point_at(const ShadingBatch& b, int lane) {
  const auto i = static_cast<std::size_t>(lane);
  ShadingPoint p;
  p.position = {b.x[i], b.y[i]};
  p.cell = b.cell[i];
  p.cls = b.cls[i];
  p.parameterization = b.parameterization[i];
  p.st = {b.s[i], b.t[i]};
  p.tensor = {b.txx[i], b.txy[i], b.tyy[i]};
  p.eigen.lambda1 = b.lambda1[i];
  p.eigen.lambda2 = b.lambda2[i];
  p.eigen.major = {b.major_x[i], b.major_y[i]};
  p.eigen.minor = {-b.major_y[i], b.major_x[i]};
  p.eigen.isotropic = b.isotropic[i];
  p.invariants = {b.tau[i], b.tau_r[i], b.det[i], b.trace[i]};
  p.per_pixel = {b.ds_dx[i], b.ds_dy[i], b.dt_dx[i], b.dt_dy[i]};
  p.footprint = b.footprint;
  p.pixel_world = b.pixel_world[i];
  p.has_phase[0] = b.has_phase_minor[i];
  p.has_phase[1] = b.has_phase_major[i];
  p.phase_reference[0] = b.reference_minor[i];
  p.phase_reference[1] = b.reference_major[i];
  p.phase_rate[0] = b.phase_rate[0], p.phase_rate[1] = b.phase_rate[1];
  p.phase = {b.phase_minor[i], b.phase_major[i]};
  p.phase_per_pixel = {b.pds_dx[i], b.pds_dy[i], b.pdt_dx[i], b.pdt_dy[i]};
  return p;
}

}  // namespace tl
