#include "topology/tensorline.h"

#include <algorithm>
#include <cmath>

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

Tensorline TensorlineTracer::trace(Vec2 seed, Vec2 direction, EigenField field, int ignore_point,
                                   const std::function<bool(Vec2)>& inside_region) const {
  Tensorline line;
  line.field = field;
  line.points.push_back(seed);
  const double dl = length(direction);
  Vec2 heading = dl > 0 ? (1.0 / dl) * direction : Vec2{1, 0};
  Vec2 p = seed;
  double h = std::clamp(params_.initial_step, params_.min_step, params_.max_step);
  bool left_start = ignore_point < 0;
  bool left_seed = false;  // for closed-orbit detection: the line has moved away from its seed
  const Vec2 start_heading = heading;
  const double cos_max_deviation = std::cos(params_.max_deviation_degrees * kDegree);
  {
    const auto t = source_.sample(seed);
    if (t) {
      const Eigen2 e = eigen_decompose(*t);
      const Vec2 v = field == EigenField::kMajor ? e.major : e.minor;
      if (!e.isotropic &&
          std::abs(dot(v, heading)) < std::cos(params_.max_start_deviation_degrees * kDegree)) {
        line.stop = StopReason::kOffField;
        return line;
      }
    }
  }
  int tiny_run = 0;  // consecutive accepted steps shorter than 10·tolerance
  std::size_t tiny_run_start = 0;
  double tiny_run_length = 0;

  for (int step = 0; step < params_.max_steps; ++step) {
    // Anisotropy at the current point.
    const auto t = source_.sample(p);
    if (!t) {
      line.stop = StopReason::kBoundary;
      return line;
    }
    if (relative_shear(*t) < params_.min_relative_shear) {
      // Move the end back along the last segment to where τ_R crosses the threshold.
      if (line.points.size() >= 2) {
        const Vec2 a = line.points[line.points.size() - 2];
        double lo = 0, hi = 1;  // a + lo·(p − a) is above the threshold, hi below
        for (int k = 0; k < 50; ++k) {
          const double mid = 0.5 * (lo + hi);
          const auto tm = source_.sample(a + mid * (p - a));
          (tm && relative_shear(*tm) >= params_.min_relative_shear ? lo : hi) = mid;
        }
        line.length -= (1 - lo) * length(p - a);
        line.points.back() = a + lo * (p - a);
      }
      line.stop = StopReason::kLowAnisotropy;
      return line;
    }
    // Adaptive step: step doubling until the error estimate is below tolerance.
    Vec2 next{};
    bool accepted = false;
    while (!accepted) {
      if (h < params_.min_step) {
        line.stop = StopReason::kStepUnderflow;
        return line;
      }
      Vec2 full, half, two_halves;
      const bool ok_full = rk4(p, h, field, heading, full);
      bool ok_half = ok_full && rk4(p, 0.5 * h, field, heading, half);
      Vec2 mid_heading = heading;
      if (ok_half && length(half - p) > 0) mid_heading = (1.0 / length(half - p)) * (half - p);
      ok_half = ok_half && rk4(half, 0.5 * h, field, mid_heading, two_halves);
      if (!ok_full || !ok_half) {
        // A stage left the domain. Near the boundary with a small step: clip the straight
        // continuation exactly at the boundary and stop.
        if (h <= 4 * params_.min_step || h <= params_.tolerance) {
          Vec2 dir;
          if (!direction_at(p, field, heading, dir)) dir = heading;
          double lo = 0, hi = h;
          const auto inside = [&](double s) { return source_.sample(p + s * dir).has_value(); };
          if (inside(hi)) hi = 2 * h;  // the stage, not the end point, was outside
          for (int k = 0; k < 60 && hi - lo > 1e-12 * h; ++k) {
            const double mid = 0.5 * (lo + hi);
            (inside(mid) ? lo : hi) = mid;
          }
          const Vec2 end = p + lo * dir;
          line.length += length(end - p);
          line.points.push_back(end);
          line.stop = StopReason::kBoundary;
          return line;
        }
        h *= 0.25;
        continue;
      }
      const double err = length(two_halves - full) / 15.0;
      if (err <= params_.tolerance || h <= params_.min_step) {
        next = two_halves + (1.0 / 15.0) * (two_halves - full);  // Richardson extrapolation
        if (!follows_field(p, next, field, cos_max_deviation)) {
          if (h <= params_.min_step) {
            line.stop = StopReason::kOffField;
            return line;
          }
          h = std::max(0.5 * h, params_.min_step);
          continue;
        }
        accepted = true;
        const double grow = err > 0 ? 0.9 * std::pow(params_.tolerance / err, 0.2) : 2.0;
        h = std::min(params_.max_step, h * std::clamp(grow, 0.2, 2.0));
      } else {
        h *= std::clamp(0.9 * std::pow(params_.tolerance / err, 0.2), 0.2, 0.9);
      }
    }
    const Vec2 previous = p, previous_heading = heading;
    const Vec2 delta = next - p;
    const double dlen = length(delta);
    if (dlen < 10 * params_.tolerance) {
      if (tiny_run++ == 0) tiny_run_start = line.points.size(), tiny_run_length = line.length;
      if (tiny_run >= params_.max_tiny_steps) {
        line.points.resize(tiny_run_start);
        line.length = tiny_run_length;
        line.stop = StopReason::kStepCollapse;
        return line;
      }
    } else {
      tiny_run = 0;
    }
    if (dlen > 0) heading = (1.0 / dlen) * delta;
    line.length += dlen;
    p = next;

    if (inside_region && !inside_region(p)) {
      line.points.push_back(p);
      line.stop = StopReason::kLeftRegion;
      return line;
    }
    if (!source_.sample(p)) {
      // Rare: the extrapolated point fell just outside although all stages were inside.
      line.points.push_back(p);
      line.stop = StopReason::kBoundary;
      return line;
    }
    line.points.push_back(p);

    if (!left_start && length(p - degenerate_[ignore_point].position) >
                           2 * std::max(params_.snap_radius, degenerate_[ignore_point].radius))
      left_start = true;
    const int snap = nearby_degenerate_point(p, left_start ? -1 : ignore_point);
    if (snap >= 0) {
      line.points.push_back(degenerate_[snap].position);
      line.length += length(degenerate_[snap].position - p);
      line.stop = StopReason::kDegeneratePoint;
      line.degenerate_point = snap;
      return line;
    }
    // Closed orbit: after leaving the seed, the step crosses the line through the seed normal
    // to the start heading (a Poincaré section), in the same direction, close to the seed.
    if (left_seed) {
      const double d0 = dot(previous - seed, start_heading), d1 = dot(p - seed, start_heading);
      if (d0 < 0 && d1 >= 0) {
        // Land on the section by re-integrating the step to it (a chord would miss the seed by
        // its sagitta): Newton on the step length, d(distance)/dh ≈ heading·start_heading.
        double hc = dlen * d0 / (d0 - d1);
        Vec2 q = previous + (d0 / (d0 - d1)) * (p - previous);
        for (int k = 0; k < 4; ++k) {
          if (!rk4(previous, hc, field, previous_heading, q)) break;
          hc -= dot(q - seed, start_heading) / std::max(0.1, dot(previous_heading, start_heading));
        }
        if (length(q - seed) <= params_.closing_radius) {
          line.points.back() = seed;  // the orbit closes exactly at its seed
          line.stop = StopReason::kClosedOrbit;
          return line;
        }
      }
    }
    if (!left_seed && length(p - seed) > 2 * params_.closing_radius) left_seed = true;
    if (line.length > params_.max_length) {
      line.stop = StopReason::kLengthCap;
      return line;
    }
  }
  line.stop = StopReason::kLengthCap;
  return line;
}

}  // namespace tl
