// The camera matrices written to EXR metadata: a world point seen at film position (fx, fy)
// maps to NDC (fx/W, fy/H), for both cameras.
#include <gtest/gtest.h>

#include "render/camera.h"

namespace tl {
namespace {

Vec3 apply(const std::array<double, 16>& m, Vec3 p, double& w) {
  const double v[4] = {p.x, p.y, p.z, 1};
  double o[4] = {0, 0, 0, 0};
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) o[r] += m[static_cast<std::size_t>(4 * r + c)] * v[c];
  w = o[3];
  return {o[0] / o[3], o[1] / o[3], o[2] / o[3]};
}

void expect_projects_to_film(const Camera& cam, int width, int height) {
  for (const Vec2 f : {Vec2{0.5, 0.5}, Vec2{37.25, 11.5}, Vec2{width - 0.1, height - 3.0}}) {
    const Ray r = cam.generate(f.x, f.y).ray;
    const Vec3 p = r.origin + 2.5 * r.direction;  // any point along the ray
    double w = 0;
    const Vec3 ndc = apply(cam.world_to_ndc(), p, w);
    EXPECT_NEAR(ndc.x, f.x / width, 1e-12);
    EXPECT_NEAR(ndc.y, f.y / height, 1e-12);
    const Vec3 c = apply(cam.world_to_camera(), p, w);
    EXPECT_NEAR(-c.z, cam.depth(r, 2.5), 1e-12);  // camera space looks along −z
  }
}

TEST(CameraMatrices, OrthographicWorldToNdc) {
  const CameraFrame f = CameraFrame::look_at({0.3, -0.2, 4}, {0.1, 0.1, 0}, {0, 1, 0});
  expect_projects_to_film(Camera(OrthographicCamera(f, 3.0, 160, 90), f), 160, 90);
}

TEST(CameraMatrices, PerspectiveWorldToNdc) {
  const CameraFrame f = CameraFrame::look_at({1, -2, 3}, {0, 0, 0}, {0, 0, 1});
  expect_projects_to_film(Camera(PerspectiveCamera(f, 40, 120, 80), f), 120, 80);
}

}  // namespace
}  // namespace tl
