// tensorline.h — integral lines of the major or minor eigenvector field.
//
// Classical RK4 with adaptive steps by step doubling: one step of h and two of h/2 are
// compared, the error estimate |y_h − y_h/2| / 15 must stay below `tolerance` (a length), and
// the next step is h·clamp(0.9·(tol/err)^(1/5), 0.2, 2). Eigenvectors are lines, not arrows:
// at every RK stage the eigenvector is flipped to agree with the direction of the last
// accepted step, never with a rejected one or with another stage.
//
// A line stops, and records why, when it
//   - leaves the domain: the last segment is clipped at the boundary by bisection on the
//     inside test to 1e-12 of the step (kBoundary);
//   - comes within `snap_radius` of a degenerate point: the point itself is appended
//     (kDegeneratePoint, with its index);
//   - reaches a tensor with τ_R below `min_relative_shear` (kLowAnisotropy; the end is moved
//     back along the last segment to the crossing of the threshold);
//   - returns to its seed: a step crosses the line through the seed normal to the start
//     direction, in the start direction, within `closing_radius` of the seed, after the line
//     has been farther than 2·closing_radius away (kClosedOrbit; the last point is the seed);
//   - exceeds `max_length` (kLengthCap) or `max_steps` accepted steps (kLengthCap too);
//   - needs a step below `min_step` (kStepUnderflow);
//   - leaves a caller-given region (kLeftRegion; used to split a cell);
//   - cannot follow its field (kOffField): the start direction is more than
//     `max_start_deviation_degrees` off the field's eigenvector at the seed, or no step down to
//     `min_step` keeps its chord within `max_deviation_degrees` of the eigenvector at the
//     chord's midpoint. The midpoint test is exact for a circular arc (its chord is parallel to
//     the tangent at the middle), so a smooth line passes it at a step whose local error
//     already meets `tolerance`; it fails where the integrator averages eigenvectors pointing
//     different ways — a line started across its field, which would otherwise crawl in
//     thousands of tiny steps;
//   - collapses (kStepCollapse): `max_tiny_steps` accepted steps in a row each shorter than
//     10·tolerance. The crawl is cut off where the collapse began, so it is never part of a
//     line.
// `max_steps` is clamped to a hard limit so that no input can make a line run forever.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "topology/degenerate_points.h"
#include "topology/eigen_field.h"

namespace tl {

enum class StopReason {
  kBoundary,
  kDegeneratePoint,
  kLowAnisotropy,
  kClosedOrbit,
  kLengthCap,
  kStepUnderflow,
  kLeftRegion,
  kJoinedLine,  // set by the topology graph: the line converged onto an earlier one
  kOffField,
  kStepCollapse,
};
const char* to_string(StopReason r);

// Lengths of 0 are "not set": the topology stage derives them from the mesh (see
// derive_tensorline_params); a tracer used on its own falls back to the values in brackets.
struct TensorlineParams {
  double tolerance = 0;       // local error per step, a length [1e-6]
  double initial_step = 0;    // [1e-2]
  double min_step = 0;        // [1e-9]
  double max_step = 0;        // [5e-2]
  double max_length = 0;      // [100]
  int max_steps = 200000;     // clamped to kHardMaxSteps
  double snap_radius = 0;     // degenerate points closer than this capture the line [1e-3]
  double closing_radius = 0;  // closed-orbit detection [1e-3]
  double min_relative_shear = 1e-4;
  double relative_shear_constant = 1.0;       // A of Eq. 1 for the τ_R test
  double max_deviation_degrees = 1.0;         // a step's chord against the field at its middle
  double max_start_deviation_degrees = 15.0;  // the start direction against the field
  int max_tiny_steps = 200;                   // consecutive steps shorter than 10·tolerance
  static constexpr int kHardMaxSteps = 2'000'000;

  bool operator==(const TensorlineParams&) const = default;
};

struct Tensorline {
  std::vector<Vec2> points;
  EigenField field = EigenField::kMajor;
  StopReason stop = StopReason::kLengthCap;
  int degenerate_point = -1;  // index when stop == kDegeneratePoint
  double length = 0;
};

class TensorlineTracer {
 public:
  // `degenerate` may be empty; it must outlive the tracer.
  TensorlineTracer(const TensorSource& source, const std::vector<DegeneratePoint>& degenerate,
                   const TensorlineParams& params);

  // Traces from `seed` along `field`, starting in `direction` (need not be unit).
  // `ignore_point` is a degenerate point the line starts at (not snapped to until the line
  // has left its snap radius); `inside_region`, when given, stops the line where it turns
  // false (the last point is then the first one outside).
  Tensorline trace(Vec2 seed, Vec2 direction, EigenField field, int ignore_point = -1,
                   const std::function<bool(Vec2)>& inside_region = {}) const;

  const TensorlineParams& params() const { return params_; }

 private:
  const TensorSource& source_;
  const std::vector<DegeneratePoint>& degenerate_;
  TensorlineParams params_;

  // The unit eigenvector at p, flipped to agree with `reference`; false outside the domain.
  bool direction_at(Vec2 p, EigenField field, Vec2 reference, Vec2& out) const;
  // One RK4 step of size h; false when a stage leaves the domain.
  bool rk4(Vec2 p, double h, EigenField field, Vec2 reference, Vec2& out) const;
  int nearby_degenerate_point(Vec2 p, int ignore) const;
  // The chord from → to stays within the deviation of the field's eigenvector at its middle.
  bool follows_field(Vec2 from, Vec2 to, EigenField field, double cos_max_deviation) const;
  double relative_shear(const SymTensor2& t) const;

  // The steps of trace(), in the order it takes them (tensorline.cpp). Each stop test sets the
  // line's stop reason and returns true (false from adaptive_step) when the line ends there.
  struct Walk;
  Walk start_walk(Vec2 seed, Vec2 direction, EigenField field, int ignore_point) const;
  bool starts_off_field(const Walk& w) const;
  void clip_at_low_anisotropy(Walk& w) const;
  bool adaptive_step(Walk& w, Vec2& next) const;  // RK4 step doubling; false: the line ended
  void clip_at_boundary(Walk& w) const;
  bool move_to(Walk& w, Vec2 next, const std::function<bool(Vec2)>& inside_region) const;
  bool collapsed(Walk& w, double step_length) const;
  bool snapped(Walk& w) const;
  bool closes_orbit(const Walk& w, Vec2 previous, Vec2 previous_heading, double step_length) const;
};

}  // namespace tl
