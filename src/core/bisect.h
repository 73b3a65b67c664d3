// bisect.h — the one bisection of tensorloom: where along a parameter a predicate turns false.
//
// `inside(lo)` is taken to hold and `inside(hi)` not; each step halves [lo, hi] keeping that so,
// for `steps` steps or until hi − lo ≤ `width` (0: until the two are adjacent doubles, after
// which further steps change nothing). The tracers use lo (the last point known inside), the
// refiner's split lines hi (the first point known outside).
//
//   const Bracket b = bisect(0, 1, [&](double s) { return region.contains(a + s * (b - a)); }, 60);
#pragma once

namespace tl {

struct Bracket {
  double lo = 0, hi = 1;
};

template <typename Inside>
Bracket bisect(double lo, double hi, const Inside& inside, int steps, double width = 0) {
  for (int k = 0; k < steps && hi - lo > width; ++k) {
    const double mid = 0.5 * (lo + hi);
    (inside(mid) ? lo : hi) = mid;
  }
  return {lo, hi};
}

}  // namespace tl
