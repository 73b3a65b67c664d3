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

PerspectiveCamera::PerspectiveCamera(const CameraFrame& frame, double fov, int image_width,
                                     int image_height)
    : f_(frame),
      pixel_(2 * std::tan(0.5 * fov * std::numbers::pi / 180) / image_height),
      w_(image_width),
      h_(image_height) {}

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
