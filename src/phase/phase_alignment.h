// phase_alignment.h — how well a stripe phase follows its field: at each point, the angle
// between the phase's iso-line (perpendicular to its gradient) and the eigenvector its stripes
// should follow (major for the major field's phase), probed from the field at the same point.
//
// Points where the field is nearly isotropic say nothing about direction and are left out:
// a point counts when its relative anisotropy (λ1 − λ2) / (|λ1| + |λ2|) is at least 0.05.
//
//   AlignmentStats a = measure_phase_alignment(field, major_phase, 512);
//   // a.within_10deg: share of the 512² pixel centres over the domain's bounding box (those in
//   // the domain and anisotropic) whose stripes are within 10° of the major eigenvector
#pragma once

#include <array>
#include <cstddef>

#include "field/tensor_field.h"
#include "phase/stripe_phase.h"

namespace tl {

// The angle in degrees, [0, 90], between the iso-line of `phase` at (triangle, bary) and the
// eigenvector of `field` its stripes follow there; negative when the point is too isotropic
// to say (see the header) or the phase has no gradient there.
double phase_misalignment_deg(const TensorField2& field, const StripePhase& phase,
                              uint32_t triangle, const std::array<double, 3>& bary);

struct AlignmentStats {
  std::size_t samples = 0;  // anisotropic points measured
  double within_10deg = 0;  // share of them within 10°
  double median_deg = 0, p95_deg = 0;
};

// Over the pixel centres of a `pixels`² grid spanning the bounding box of the field's mesh.
AlignmentStats measure_phase_alignment(const TensorField2& field, const StripePhase& phase,
                                       int pixels);

}  // namespace tl
