// shading_batch.h — up to 16 samples of the plane as structure of arrays: what the renderer's
// wavefront hands the layers (layer_batch.h) after one packet of rays.
//
//   ShadingBatch b;
//   b.count = n;  b.x[i] = …; b.txx[i] = …;      // the renderer's gather stage, lane by lane
//   pad_and_analyse(b, A);                       // eigen analysis, invariants, Eq. 3: vector code
//   shade_layers(layers, b, colors);             // every layer over all lanes at once
//   ShadingPoint p = point_at(b, i);             // sample i as the scalar code sees it
//
// Every member is one of ShadingPoint's (shading_point.h), so point_at() rebuilds the exact
// shading point of a sample and a layer without a vector kernel shades it the scalar way. The
// vector kernels use only operations IEEE 754 rounds exactly (+ − × ÷ √, floor, comparisons):
// a lane gets the bits the scalar code gives for the same sample, whichever lane it sits in and
// however many lanes are filled (the padding repeats sample 0). Functions without an exact
// vector form (log2, tanh, the colour maps' table look-ups) run per lane through the scalar code.
//
// Vector code: GCC's <experimental/simd> (the Parallelism TS 2, libstdc++ since GCC 11), 16
// doubles per value. The instruction set is the build's (x86-64 baseline: SSE2, two doubles per
// register), fixed at compile time; nothing dispatches at run time.
#pragma once

#include <array>
#include <cstdint>

#include "shading/shading_point.h"

namespace tl {

constexpr int kBatchLanes = 16;  // one 4 × 4 packet of pixels
using LaneDoubles = std::array<double, kBatchLanes>;

struct ShadingBatch {
  int count = 0;  // samples 0 … count − 1; pad_and_analyse fills the rest with sample 0
  double footprint = 1.0;         // ShadingPoint::footprint, the same for all samples of one packet
  double phase_rate[2] = {0, 0};  // ShadingPoint::phase_rate, the same for the whole render
  // Gathered per sample.
  LaneDoubles x{}, y{};  // position
  std::array<uint32_t, kBatchLanes> cell{};
  std::array<CellClass, kBatchLanes> cls{};
  std::array<Parameterization, kBatchLanes> parameterization{};
  LaneDoubles s{}, t{};
  LaneDoubles txx{}, txy{}, tyy{};
  LaneDoubles ds_dx{}, ds_dy{}, dt_dx{}, dt_dy{};  // per_pixel
  LaneDoubles pixel_world{};
  std::array<bool, kBatchLanes> has_phase_minor{}, has_phase_major{};
  LaneDoubles reference_minor{}, reference_major{};    // phase_reference
  LaneDoubles phase_minor{}, phase_major{};            // phase.x, phase.y
  LaneDoubles pds_dx{}, pds_dy{}, pdt_dx{}, pdt_dy{};  // phase_per_pixel
  // Computed by pad_and_analyse (eigen_decompose_fast, compute_invariants, pattern_frequency).
  LaneDoubles lambda1{}, lambda2{}, major_x{}, major_y{};
  std::array<bool, kBatchLanes> isotropic{};
  LaneDoubles tau{}, tau_r{}, det{}, trace{};
  LaneDoubles eta_s{}, eta_t{};              // Eq. 3 of per_pixel
  LaneDoubles phase_eta_s{}, phase_eta_t{};  // Eq. 3 of phase_per_pixel
  // tanh(λ1/λ_ref), tanh(λ2/λ_ref) for the λ_ref asked last (mapped_eigenvalues), as
  // ShadingMemo keeps them for one sample; pad_and_analyse forgets them.
  mutable double tanh_ref = 0;
  mutable bool has_tanh = false;
  mutable LaneDoubles tanh1{}, tanh2{};
};

// The colours of a batch's samples, premultiplied, one array per channel.
struct LaneColors {
  LaneDoubles r{}, g{}, b{}, a{};
};

// Repeats sample 0 into the unused lanes, then computes the analysed members of every lane.
// `relative_shear_constant` is A of Eq. 1. A batch with no samples is left as it is.
void pad_and_analyse(ShadingBatch& batch, double relative_shear_constant);

// F(λ1) and F(λ2) of Eq. 2 for every lane (memo_mapped's values, tanh once per λ_ref).
void mapped_eigenvalues(const ShadingBatch& batch, const EigenvalueMapping& mapping,
                        LaneDoubles& f1, LaneDoubles& f2);

// Sample i as a scalar shading point: what the renderer's scalar path builds for it.
ShadingPoint point_at(const ShadingBatch& batch, int i);

}  // namespace tl
