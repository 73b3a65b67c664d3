// Ray differentials and η (Eq. 3) against analytic values: an orthographic camera looking
// straight at the plane (exact), and a tilted perspective camera (against finite differences
// of the projected texture coordinates).
#include <gtest/gtest.h>

#include <cmath>

#include "render/camera.h"
#include "render/ray_differentials.h"

namespace tl {
namespace {

// A triangle in z = 0 with (s, t) = (x/a + y/b, y/c): a known linear map.
TriangleSt linear_triangle(double a, double b, double c) {
  TriangleSt t;
  const Vec2 xy[3] = {{0, 0}, {2, 0}, {0, 3}};
  for (int k = 0; k < 3; ++k) {
    t.p[k] = {xy[k].x, xy[k].y, 0};
    t.st[k] = {xy[k].x / a + xy[k].y / b, xy[k].y / c};
  }
  return t;
}

TEST(RayDifferentials, OrthographicCameraOnThePlaneIsExact) {
  const double width = 4.0;
  const int w = 400, h = 300;
  const OrthographicCamera cam(CameraFrame::look_at({0.5, 0.5, 10}, {0.5, 0.5, 0}, {0, 1, 0}),
                               width, w, h);
  const double pixel = width / w;
  const TriangleSt tri = linear_triangle(0.7, 1.3, 0.4);
  for (double scale : {1.0, 0.5, 0.125}) {
    const RayWithDifferentials r = cam.generate(123.25, 77.5, scale);
    const double t = -r.ray.origin.z / r.ray.direction.z;
    const Vec3 p = r.ray.origin + t * r.ray.direction;
    Vec3 dpdx, dpdy;
    ASSERT_TRUE(hit_differentials(r, p, {0, 0, 1}, dpdx, dpdy));
    EXPECT_NEAR(dpdx.x, scale * pixel, 1e-15);
    EXPECT_NEAR(dpdy.y, -scale * pixel, 1e-15);  // film y grows downwards
    const SurfaceDerivatives d = st_derivatives(tri, dpdx, dpdy);
    // s = x/a + y/b, t = y/c: ds/dx = pixel·scale/a, ds/dy = −pixel·scale/b, dt/dy =
    // −pixel·scale/c.
    EXPECT_NEAR(d.ds_dx, scale * pixel / 0.7, 1e-12);
    EXPECT_NEAR(d.ds_dy, -scale * pixel / 1.3, 1e-12);
    EXPECT_NEAR(d.dt_dx, 0, 1e-12);
    EXPECT_NEAR(d.dt_dy, -scale * pixel / 0.4, 1e-12);
    const Eta eta = pattern_frequency(d);
    EXPECT_NEAR(eta.s, scale * pixel * std::hypot(1 / 0.7, 1 / 1.3), 1e-12);
    EXPECT_NEAR(eta.t, scale * pixel / 0.4, 1e-12);
    // Eq. 5 scales η by the mapped eigenvalues.
    const Eta enc = pattern_frequency(d, 1.4, 0.6);
    EXPECT_NEAR(enc.s, 1.4 * eta.s, 1e-12);
    EXPECT_NEAR(enc.t, 0.6 * eta.t, 1e-12);
  }
}

// Eq. 3 with every derivative non-zero (a rotated parameterization), against the norms written
// out by hand: a formula that dropped or swapped any of the four terms would differ.
TEST(RayDifferentials, EtaUsesAllFourDerivatives) {
  const SurfaceDerivatives d{0.3, -0.4, 0.12, 0.05};
  const Eta eta = pattern_frequency(d);
  EXPECT_NEAR(eta.s, 0.5, 1e-15);   // √(0.3² + 0.4²)
  EXPECT_NEAR(eta.t, 0.13, 1e-15);  // √(0.12² + 0.05²)
  const Eta enc = pattern_frequency(d, 2.0, 3.0);
  EXPECT_NEAR(enc.s, 1.0, 1e-15);
  EXPECT_NEAR(enc.t, 0.39, 1e-15);
  // A rotation of the image axes leaves η unchanged.
  const double c = std::cos(0.7), sn = std::sin(0.7);
  const SurfaceDerivatives r{c * d.ds_dx - sn * d.ds_dy, sn * d.ds_dx + c * d.ds_dy,
                             c * d.dt_dx - sn * d.dt_dy, sn * d.dt_dx + c * d.dt_dy};
  EXPECT_NEAR(pattern_frequency(r).s, 0.5, 1e-15);
  EXPECT_NEAR(pattern_frequency(r).t, 0.13, 1e-15);
}

TEST(RayDifferentials, TiltedPerspectiveMatchesFiniteDifferences) {
  const int w = 320, h = 240;
  const PerspectiveCamera cam(CameraFrame::look_at({1.0, -3.0, 2.5}, {0.3, 0.6, 0}, {0, 0, 1}), 40,
                              w, h);
  const TriangleSt tri = linear_triangle(0.9, 2.1, 0.5);
  const auto st_at = [&](double fx, double fy) {
    const Ray r = cam.generate(fx, fy).ray;
    const double t = -r.origin.z / r.direction.z;
    const Vec3 p = r.origin + t * r.direction;
    return Vec2{p.x / 0.9 + p.y / 2.1, p.y / 0.5};
  };
  for (const Vec2 px : {Vec2{160, 120}, Vec2{30.5, 200.25}, Vec2{300, 10}}) {
    const RayWithDifferentials r = cam.generate(px.x, px.y);
    const double t = -r.ray.origin.z / r.ray.direction.z;
    const Vec3 p = r.ray.origin + t * r.ray.direction;
    Vec3 dpdx, dpdy;
    ASSERT_TRUE(hit_differentials(r, p, {0, 0, 1}, dpdx, dpdy));
    const SurfaceDerivatives d = st_derivatives(tri, dpdx, dpdy);
    // The offset rays land exactly on the plane, so the differences over one pixel are exact.
    const Vec2 c = st_at(px.x, px.y), rx = st_at(px.x + 1, px.y), ry = st_at(px.x, px.y + 1);
    EXPECT_NEAR(d.ds_dx, rx.x - c.x, 1e-10);
    EXPECT_NEAR(d.dt_dx, rx.y - c.y, 1e-10);
    EXPECT_NEAR(d.ds_dy, ry.x - c.x, 1e-10);
    EXPECT_NEAR(d.dt_dy, ry.y - c.y, 1e-10);
    EXPECT_GT(std::abs(d.ds_dx) + std::abs(d.ds_dy), 0);
  }
  // Scale for several samples per pixel.
  EXPECT_DOUBLE_EQ(differential_scale_for(1), 1.0);
  EXPECT_DOUBLE_EQ(differential_scale_for(16), 0.25);
  EXPECT_DOUBLE_EQ(differential_scale_for(1024), 0.125);
}

TEST(RayDifferentials, DegenerateInputsGiveZeros) {
  TriangleSt flat = linear_triangle(1, 1, 1);
  flat.st[2] = flat.st[1];  // collapsed (s, t)
  const SurfaceDerivatives d = st_derivatives(flat, {1, 0, 0}, {0, 1, 0});
  EXPECT_EQ(d.ds_dx, 0);
  EXPECT_EQ(d.dt_dy, 0);
  RayWithDifferentials parallel{
      {{0, 0, 1}, {1, 0, 0}}, {{0, 0, 1}, {1, 0, 0}}, {{0, 0, 1}, {1, 0, 0}}};
  Vec3 a, b;
  EXPECT_FALSE(hit_differentials(parallel, {0, 0, 0}, {0, 0, 1}, a, b));
}

}  // namespace
}  // namespace tl
