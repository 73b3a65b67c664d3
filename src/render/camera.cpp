#include "render/camera.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tl {

CameraFrame CameraFrame::look_at(Vec3 eye, Vec3 target, Vec3 up) {
  CameraFrame f;
  f.eye = eye;
  f.w = normalized(eye - target);
  f.u = normalized(cross(up, f.w));
  f.v = cross(f.w, f.u);
  return f;
}

OrthographicCamera::OrthographicCamera(const CameraFrame& frame, double width, int image_width,
                                       int image_height)
    : f_(frame), pixel_(width / image_width), w_(image_width), h_(image_height) {}

RayWithDifferentials OrthographicCamera::generate(double fx, double fy, double scale) const {
  // Film position relative to the image centre, in world units; y grows downwards on film.
  const auto origin = [&](double x, double y) {
    return f_.eye + ((x - 0.5 * w_) * pixel_) * f_.u + ((0.5 * h_ - y) * pixel_) * f_.v;
  };
  const Vec3 dir = -1.0 * f_.w;
  return {{origin(fx, fy), dir}, {origin(fx + scale, fy), dir}, {origin(fx, fy + scale), dir}};
}

PerspectiveCamera::PerspectiveCamera(const CameraFrame& frame, double fov, int image_width,
                                     int image_height)
    : f_(frame),
      pixel_(2 * std::tan(0.5 * fov * std::numbers::pi / 180) / image_height),
      w_(image_width),
      h_(image_height) {}

RayWithDifferentials PerspectiveCamera::generate(double fx, double fy, double scale) const {
  const auto direction = [&](double x, double y) {
    return ((x - 0.5 * w_) * pixel_) * f_.u + ((0.5 * h_ - y) * pixel_) * f_.v - f_.w;
  };
  return {{f_.eye, direction(fx, fy)},
          {f_.eye, direction(fx + scale, fy)},
          {f_.eye, direction(fx, fy + scale)}};
}

std::array<double, 16> Camera::world_to_camera() const {
  const CameraFrame& f = frame_;
  return {f.u.x, f.u.y, f.u.z, -dot(f.u, f.eye),  //
          f.v.x, f.v.y, f.v.z, -dot(f.v, f.eye),  //
          f.w.x, f.w.y, f.w.z, -dot(f.w, f.eye),  //
          0,     0,     0,     1};
}

std::array<double, 16> Camera::world_to_ndc() const {
  std::array<double, 16> ndc{};  // camera → NDC
  std::visit(
      [&](const auto& c) {
        const double sx = 1.0 / (c.width() * c.pixel_size()),
                     sy = 1.0 / (c.height() * c.pixel_size());
        if (is_orthographic())
          ndc = {sx, 0, 0, 0.5, 0, -sy, 0, 0.5, 0, 0, -1, 0, 0, 0, 0, 1};
        else  // x/(−z), y/(−z) on the image plane at distance 1; w = −z
          ndc = {sx, 0, -0.5, 0, 0, -sy, -0.5, 0, 0, 0, -1, 0, 0, 0, -1, 0};
      },
      c_);
  const std::array<double, 16> m = world_to_camera();
  std::array<double, 16> out{};
  for (int r = 0; r < 4; ++r)
    for (int k = 0; k < 4; ++k)
      for (int j = 0; j < 4; ++j) out[4 * r + k] += ndc[4 * r + j] * m[4 * j + k];
  return out;
}

double differential_scale_for(int spp) {
  return std::max(0.125, 1.0 / std::sqrt(static_cast<double>(std::max(1, spp))));
}

}  // namespace tl
