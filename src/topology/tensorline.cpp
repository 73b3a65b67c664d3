#include "topology/tensorline.h"

#include <algorithm>
#include <cmath>

#include "core/bisect.h"
#include "field/eigen2.h"
#include "field/invariants.h"

namespace tl {
namespace {
constexpr double kDegree = 3.14159265358979323846 / 180;
}  // namespace

const char* to_string(StopReason r) {
  switch (r) {
    case StopReason::kBoundary:
      return "boundary";
    case StopReason::kDegeneratePoint:
      return "degenerate_point";
    case StopReason::kLowAnisotropy:
      return "low_anisotropy";
    case StopReason::kClosedOrbit:
      return "closed_orbit";
    case StopReason::kLengthCap:
      return "length_cap";
    case StopReason::kStepUnderflow:
      return "step_underflow";
    case StopReason::kJoinedLine:
      return "joined_line";
    case StopReason::kLeftRegion:
      return "left_region";
    case StopReason::kOffField:
      return "off_field";
    case StopReason::kStepCollapse:
      return "step_collapse";
  }
  return "unknown";
}

TensorlineTracer::TensorlineTracer(const TensorSource& source,
                                   const std::vector<DegeneratePoint>& degenerate,
                                   const TensorlineParams& params)
    : source_(source), degenerate_(degenerate), params_(params) {
  params_.max_steps = std::clamp(params_.max_steps, 1, TensorlineParams::kHardMaxSteps);
  const auto fallback = [](double& v, double value) {
    if (!(v > 0)) v = value;
  };
  fallback(params_.tolerance, 1e-6);
  fallback(params_.initial_step, 1e-2);
  fallback(params_.min_step, 1e-9);
  fallback(params_.max_step, 5e-2);
  fallback(params_.max_length, 100);
  fallback(params_.snap_radius, 1e-3);
  fallback(params_.closing_radius, 1e-3);
}

double TensorlineTracer::relative_shear(const SymTensor2& t) const {
  return compute_invariants(eigen_decompose(t), params_.relative_shear_constant).tau_r;
}

bool TensorlineTracer::direction_at(Vec2 p, EigenField field, Vec2 reference, Vec2& out) const {
  const auto t = source_.sample(p);
  if (!t) return false;
  const Eigen2 e = eigen_decompose(*t);
  out = field == EigenField::kMajor ? e.major : e.minor;
  if (dot(out, reference) < 0) out = -1.0 * out;
  return true;
}

bool TensorlineTracer::rk4(Vec2 p, double h, EigenField field, Vec2 reference, Vec2& out) const {
  Vec2 k1, k2, k3, k4;
  if (!direction_at(p, field, reference, k1)) return false;
  if (!direction_at(p + (0.5 * h) * k1, field, reference, k2)) return false;
  if (!direction_at(p + (0.5 * h) * k2, field, reference, k3)) return false;
  if (!direction_at(p + h * k3, field, reference, k4)) return false;
  out = p + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
  return true;
}

bool TensorlineTracer::follows_field(Vec2 from, Vec2 to, EigenField field,
                                     double cos_max_deviation) const {
  const Vec2 d = to - from;
  const double len = length(d);
  if (!(len > 0)) return true;
  const auto t = source_.sample(0.5 * (from + to));
  if (!t) return true;  // the boundary handling decides
  const Eigen2 e = eigen_decompose(*t);
  if (e.isotropic) return true;
  const Vec2 v = field == EigenField::kMajor ? e.major : e.minor;
  return std::abs(dot(v, d)) >= cos_max_deviation * len;
}

int TensorlineTracer::nearby_degenerate_point(Vec2 p, int ignore) const {
  // The nearest point whose capture radius (the snap radius, or a structure's own) holds p.
  int best = -1;
  double best_d = 1e300;
  for (std::size_t i = 0; i < degenerate_.size(); ++i) {
    if (static_cast<int>(i) == ignore) continue;
    const double d = length(degenerate_[i].position - p);
    if (d <= std::max(params_.snap_radius, degenerate_[i].radius) && d < best_d)
      best = static_cast<int>(i), best_d = d;
  }
  return best;
}

// One trace in progress: the line so far, where it is and which way it goes, and what the
// stop tests remember between steps.
struct TensorlineTracer::Walk {
  Tensorline line;
  Vec2 seed, p, heading, start_heading;
  EigenField field = EigenField::kMajor;
  int ignore_point = -1;
  double h = 0;  // the step size, adapted
  double cos_max_deviation = 1;
  bool left_start = true;  // the line has left the snap radius of the point it starts at
  bool left_seed = false;  // for closed-orbit detection: the line has moved away from its seed
  int tiny_run = 0;        // consecutive accepted steps shorter than 10·tolerance
  std::size_t tiny_run_start = 0;
  double tiny_run_length = 0;
};

TensorlineTracer::Walk TensorlineTracer::start_walk(Vec2 seed, Vec2 direction, EigenField field,
                                                    int ignore_point) const {
  Walk w;
  w.line.field = field;
  w.line.points.push_back(seed);
  const double dl = length(direction);
  w.heading = dl > 0 ? (1.0 / dl) * direction : Vec2{1, 0};
  w.seed = w.p = seed;
  w.start_heading = w.heading;
  w.field = field;
  w.ignore_point = ignore_point;
  w.h = std::clamp(params_.initial_step, params_.min_step, params_.max_step);
  w.cos_max_deviation = std::cos(params_.max_deviation_degrees * kDegree);
  w.left_start = ignore_point < 0;
  return w;
}

bool TensorlineTracer::starts_off_field(const Walk& w) const {
  const auto t = source_.sample(w.seed);
  if (!t) return false;  // the first step's sample stops it at the boundary
  const Eigen2 e = eigen_decompose(*t);
  const Vec2 v = w.field == EigenField::kMajor ? e.major : e.minor;
  return !e.isotropic &&
         std::abs(dot(v, w.heading)) < std::cos(params_.max_start_deviation_degrees * kDegree);
}

void TensorlineTracer::clip_at_low_anisotropy(Walk& w) const {
  // Move the end back along the last segment to where τ_R crosses the threshold.
  Tensorline& line = w.line;
  if (line.points.size() >= 2) {
    const Vec2 a = line.points[line.points.size() - 2], p = w.p;
    const Bracket b = bisect(  // a + lo·(p − a) is above the threshold, hi below
        0, 1,
        [&](double s) {
          const auto t = source_.sample(a + s * (p - a));
          return t && relative_shear(*t) >= params_.min_relative_shear;
        },
        50);
    line.length -= (1 - b.lo) * length(p - a);
    line.points.back() = a + b.lo * (p - a);
  }
  line.stop = StopReason::kLowAnisotropy;
}

void TensorlineTracer::clip_at_boundary(Walk& w) const {
  // A stage left the domain with a small step: the straight continuation, clipped exactly at
  // the boundary, ends the line.
  Vec2 dir;
  if (!direction_at(w.p, w.field, w.heading, dir)) dir = w.heading;
  const auto inside = [&](double s) { return source_.sample(w.p + s * dir).has_value(); };
  const double hi = inside(w.h) ? 2 * w.h : w.h;  // the stage, not the end point, was outside
  const Bracket b = bisect(0, hi, inside, 60, 1e-12 * w.h);
  const Vec2 end = w.p + b.lo * dir;
  w.line.length += length(end - w.p);
  w.line.points.push_back(end);
  w.line.stop = StopReason::kBoundary;
}

bool TensorlineTracer::adaptive_step(Walk& w, Vec2& next) const {
  // Step doubling until the error estimate is below tolerance.
  for (;;) {
    if (w.h < params_.min_step) {
      w.line.stop = StopReason::kStepUnderflow;
      return false;
    }
    Vec2 full, half, two_halves;
    const bool ok_full = rk4(w.p, w.h, w.field, w.heading, full);
    bool ok_half = ok_full && rk4(w.p, 0.5 * w.h, w.field, w.heading, half);
    Vec2 mid_heading = w.heading;
    if (ok_half && length(half - w.p) > 0) mid_heading = (1.0 / length(half - w.p)) * (half - w.p);
    ok_half = ok_half && rk4(half, 0.5 * w.h, w.field, mid_heading, two_halves);
    if (!ok_full || !ok_half) {
      if (w.h <= 4 * params_.min_step || w.h <= params_.tolerance) {
        clip_at_boundary(w);
        return false;
      }
      w.h *= 0.25;
      continue;
    }
    const double err = length(two_halves - full) / 15.0;
    if (!(err <= params_.tolerance || w.h <= params_.min_step)) {  // (NaN: a smaller step)
      w.h *= std::clamp(0.9 * std::pow(params_.tolerance / err, 0.2), 0.2, 0.9);
      continue;
    }
    next = two_halves + (1.0 / 15.0) * (two_halves - full);  // Richardson extrapolation
    if (!follows_field(w.p, next, w.field, w.cos_max_deviation)) {
      if (w.h <= params_.min_step) {
        w.line.stop = StopReason::kOffField;
        return false;
      }
      w.h = std::max(0.5 * w.h, params_.min_step);
      continue;
    }
    const double grow = err > 0 ? 0.9 * std::pow(params_.tolerance / err, 0.2) : 2.0;
    w.h = std::min(params_.max_step, w.h * std::clamp(grow, 0.2, 2.0));
    return true;
  }
}

bool TensorlineTracer::collapsed(Walk& w, double step_length) const {
  if (!(step_length < 10 * params_.tolerance)) {
    w.tiny_run = 0;
    return false;
  }
  if (w.tiny_run++ == 0) w.tiny_run_start = w.line.points.size(), w.tiny_run_length = w.line.length;
  if (w.tiny_run < params_.max_tiny_steps) return false;
  w.line.points.resize(w.tiny_run_start);
  w.line.length = w.tiny_run_length;
  w.line.stop = StopReason::kStepCollapse;
  return true;
}

bool TensorlineTracer::snapped(Walk& w) const {
  if (!w.left_start && length(w.p - degenerate_[w.ignore_point].position) >
                           2 * std::max(params_.snap_radius, degenerate_[w.ignore_point].radius))
    w.left_start = true;
  const int snap = nearby_degenerate_point(w.p, w.left_start ? -1 : w.ignore_point);
  if (snap < 0) return false;
  w.line.points.push_back(degenerate_[snap].position);
  w.line.length += length(degenerate_[snap].position - w.p);
  w.line.stop = StopReason::kDegeneratePoint;
  w.line.degenerate_point = snap;
  return true;
}

bool TensorlineTracer::closes_orbit(const Walk& w, Vec2 previous, Vec2 previous_heading,
                                    double step_length) const {
  // After leaving the seed, the step crosses the line through the seed normal to the start
  // heading (a Poincaré section), in the same direction, close to the seed.
  if (!w.left_seed) return false;
  const double d0 = dot(previous - w.seed, w.start_heading),
               d1 = dot(w.p - w.seed, w.start_heading);
  if (!(d0 < 0 && d1 >= 0)) return false;
  // Land on the section by re-integrating the step to it (a chord would miss the seed by its
  // sagitta): Newton on the step length, d(distance)/dh ≈ heading·start_heading.
  double hc = step_length * d0 / (d0 - d1);
  Vec2 q = previous + (d0 / (d0 - d1)) * (w.p - previous);
  for (int k = 0; k < 4; ++k) {
    if (!rk4(previous, hc, w.field, previous_heading, q)) break;
    hc -= dot(q - w.seed, w.start_heading) / std::max(0.1, dot(previous_heading, w.start_heading));
  }
  return length(q - w.seed) <= params_.closing_radius;
}

bool TensorlineTracer::move_to(Walk& w, Vec2 next,
                               const std::function<bool(Vec2)>& inside_region) const {
  const Vec2 previous = w.p, previous_heading = w.heading;
  const Vec2 delta = next - w.p;
  const double dlen = length(delta);
  if (collapsed(w, dlen)) return true;
  if (dlen > 0) w.heading = (1.0 / dlen) * delta;
  w.line.length += dlen;
  w.p = next;
  w.line.points.push_back(w.p);
  if (inside_region && !inside_region(w.p)) {
    w.line.stop = StopReason::kLeftRegion;
    return true;
  }
  if (!source_.sample(w.p)) {
    // Rare: the extrapolated point fell just outside although all stages were inside.
    w.line.stop = StopReason::kBoundary;
    return true;
  }
  if (snapped(w)) return true;
  if (closes_orbit(w, previous, previous_heading, dlen)) {
    w.line.points.back() = w.seed;  // the orbit closes exactly at its seed
    w.line.stop = StopReason::kClosedOrbit;
    return true;
  }
  if (!w.left_seed && length(w.p - w.seed) > 2 * params_.closing_radius) w.left_seed = true;
  if (w.line.length > params_.max_length) {
    w.line.stop = StopReason::kLengthCap;
    return true;
  }
  return false;
}

Tensorline TensorlineTracer::trace(Vec2 seed, Vec2 direction, EigenField field, int ignore_point,
                                   const std::function<bool(Vec2)>& inside_region) const {
  Walk w = start_walk(seed, direction, field, ignore_point);
  if (starts_off_field(w)) {
    w.line.stop = StopReason::kOffField;
    return w.line;
  }
  for (int step = 0; step < params_.max_steps; ++step) {
    const auto t = source_.sample(w.p);
    if (!t) {
      w.line.stop = StopReason::kBoundary;
      return w.line;
    }
    if (relative_shear(*t) < params_.min_relative_shear) {
      clip_at_low_anisotropy(w);
      return w.line;
    }
    Vec2 next{};
    if (!adaptive_step(w, next) || move_to(w, next, inside_region)) return w.line;
  }
  w.line.stop = StopReason::kLengthCap;
  return w.line;
}

}  // namespace tl
