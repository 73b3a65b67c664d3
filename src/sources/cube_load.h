// cube_load.h — the paper's test data: an elastic cube loaded at points of its top face.
//
// World frame: the cube is [−h, h]³ (h = `half_size`, default 1), z up, the top face at
// z = +h. A load of magnitude P > 0 at a top-face point pushes down into the cube; P < 0
// pulls. Each load's stress is the Boussinesq half-space solution (the cube's other faces are
// not modelled: this is the analytic field that FEM data of the paper approximates), and
// several loads superpose. Tension is positive.
//
//   one-point load   P at the centre of the top face, (0, 0, h)
//   two-point load   +P at (−d, 0, h) and −P at (+d, 0, h), default d = h/2
//
// Singularities. The stress grows like 1/ρ² towards a load point. Points closer to the top
// face than `min_depth` (absolute, default 1e-3) are evaluated at depth `min_depth` instead, so a
// cut that touches the top face (e.g. `y=0`) stays finite; the field there is then a clamped
// value, not the true (infinite) one. Keep cuts off the top face where that matters.
#pragma once

#include <vector>

#include "sources/boussinesq.h"

namespace tl {

struct PointLoad {
  double x = 0, y = 0;   // position on the top face
  double magnitude = 1;  // P; positive pushes into the body
};

struct CubeLoadCase {
  double half_size = 1.0;
  double poisson = 0.3;
  double min_depth = 1e-3;  // absolute; see the clamp above
  std::vector<PointLoad> loads;

  // World-frame stress at p (the depth clamp applied).
  Stress3 stress_at(Vec3 p) const;
  // Throws InputError when a parameter is impossible (ν outside (−1, 0.5), h ≤ 0, no load,
  // a load outside the top face, non-finite values).
  void validate() const;
};

CubeLoadCase one_point_load(double magnitude = 1.0, double poisson = 0.3);
CubeLoadCase two_point_load(double magnitude = 1.0, double poisson = 0.3,
                            double half_separation = 0.5);

}  // namespace tl
