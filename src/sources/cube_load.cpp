#include "sources/cube_load.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/error.h"

namespace tl {

Stress3 CubeLoadCase::stress_at(Vec3 p) const {
  const double depth = std::max(half_size - p.z, min_depth);
  Stress3 total;
  for (const PointLoad& load : loads) {
    Stress3 s = boussinesq_stress(load.magnitude, poisson, p.x - load.x, p.y - load.y, depth);
    // The half-space frame's third axis points down (depth = h − z): the components that mix
    // z with one in-plane axis change sign in the world frame.
    s.xz = -s.xz;
    s.yz = -s.yz;
    total = total + s;
  }
  return total;
}

void CubeLoadCase::validate() const {
  auto fail = [](const std::string& what, const std::string& fix) {
    throw InputError("", "load case", what, fix);
  };
  if (!(half_size > 0) || !std::isfinite(half_size))
    fail("the cube half size must be positive, got " + std::to_string(half_size), "use e.g. 1");
  if (!(poisson > -1.0 && poisson < 0.5))
    fail("Poisson's ratio must lie in (−1, 0.5), got " + std::to_string(poisson),
         "use e.g. 0.3 (steel) or 0.45 (rubber-like)");
  if (!(min_depth > 0) || !std::isfinite(min_depth))
    fail("the minimum depth must be positive, got " + std::to_string(min_depth), "use e.g. 1e-3");
  if (loads.empty()) fail("no load given", "give at least one load");
  for (const PointLoad& l : loads) {
    if (!std::isfinite(l.x) || !std::isfinite(l.y) || !std::isfinite(l.magnitude))
      fail("a load has a non-finite position or magnitude", "give finite numbers");
    if (std::abs(l.x) > half_size || std::abs(l.y) > half_size)
      fail("a load at (" + std::to_string(l.x) + ", " + std::to_string(l.y) +
               ") lies outside the top face [−h, h]²",
           "place loads inside the top face");
  }
}

CubeLoadCase one_point_load(double magnitude, double poisson) {
  CubeLoadCase c;
  c.poisson = poisson;
  c.loads = {{0.0, 0.0, magnitude}};
  return c;
}

CubeLoadCase two_point_load(double magnitude, double poisson, double half_separation) {
  CubeLoadCase c;
  c.poisson = poisson;
  c.loads = {{-half_separation, 0.0, magnitude}, {half_separation, 0.0, -magnitude}};
  return c;
}

}  // namespace tl
