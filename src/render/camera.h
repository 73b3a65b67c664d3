// camera.h — cameras that generate rays with differentials (pbrt's formulation).
//
// A pixel (x, y) covers [x, x+1] × [y, y+1] of the image, y down. For a sample at film
// position (fx, fy) the camera returns the ray and two offset rays one pixel to the right and
// one pixel down; materials use them to measure the image-space derivatives of (s, t)
// (Eq. 3). With several samples per pixel the offsets are scaled by max(1/8, 1/√spp), as in
// pbrt, so a pattern is filtered over the area one sample stands for.
//
//   OrthographicCamera  looks along −w from `eye`; `width` world units span the image width.
//   PerspectiveCamera   pinhole at `eye` looking at `target`, vertical field of view in degrees.
#pragma once

#include <array>
#include <variant>

#include "field/vec.h"

namespace tl {

struct Ray {
  Vec3 origin, direction;  // direction need not be unit
};

struct RayWithDifferentials {
  Ray ray, dx, dy;  // the main ray and the rays one (scaled) pixel right and down
};

struct CameraFrame {
  Vec3 eye, u, v, w;  // right, up, backwards (the camera looks along −w)

  static CameraFrame look_at(Vec3 eye, Vec3 target, Vec3 up);
};

class OrthographicCamera {
 public:
  OrthographicCamera(const CameraFrame& frame, double width, int image_width, int image_height);
  RayWithDifferentials generate(double fx, double fy, double differential_scale = 1.0) const;
  double pixel_size() const { return pixel_; }
  int width() const { return w_; }
  int height() const { return h_; }

 private:
  CameraFrame f_;
  double pixel_;  // world units per pixel
  int w_, h_;
};

class PerspectiveCamera {
 public:
  PerspectiveCamera(const CameraFrame& frame, double vertical_fov_degrees, int image_width,
                    int image_height);
  RayWithDifferentials generate(double fx, double fy, double differential_scale = 1.0) const;
  double pixel_size() const { return pixel_; }  // at distance 1
  int width() const { return w_; }
  int height() const { return h_; }

 private:
  CameraFrame f_;
  double pixel_;  // image-plane units per pixel at distance 1
  int w_, h_;
};

// The two generate() are defined here so that the renderer's call writes the 144-byte ray
// straight into its packet (out of line, it was built in a temporary and copied: the copy's
// loads stalled on the callee's stores, 2 % of the glyph scene).
inline RayWithDifferentials OrthographicCamera::generate(double fx, double fy, double scale) const {
  // Film position relative to the image centre, in world units; y grows downwards on film.
  const auto origin = [&](double x, double y) {
    return f_.eye + ((x - 0.5 * w_) * pixel_) * f_.u + ((0.5 * h_ - y) * pixel_) * f_.v;
  };
  const Vec3 dir = -1.0 * f_.w;
  return {{origin(fx, fy), dir}, {origin(fx + scale, fy), dir}, {origin(fx, fy + scale), dir}};
}

inline RayWithDifferentials PerspectiveCamera::generate(double fx, double fy, double scale) const {
  const auto direction = [&](double x, double y) {
    return ((x - 0.5 * w_) * pixel_) * f_.u + ((0.5 * h_ - y) * pixel_) * f_.v - f_.w;
  };
  return {{f_.eye, direction(fx, fy)},
          {f_.eye, direction(fx + scale, fy)},
          {f_.eye, direction(fx, fy + scale)}};
}

// Either camera behind one interface, plus what the film's metadata records.
class Camera {
 public:
  explicit Camera(OrthographicCamera c, CameraFrame frame) : c_(c), frame_(frame) {}
  explicit Camera(PerspectiveCamera c, CameraFrame frame) : c_(c), frame_(frame) {}

  RayWithDifferentials generate(double fx, double fy, double differential_scale = 1.0) const {
    return std::visit([&](const auto& c) { return c.generate(fx, fy, differential_scale); }, c_);
  }
  bool is_orthographic() const { return std::holds_alternative<OrthographicCamera>(c_); }
  // World units per pixel everywhere in the image (orthographic); 0 for a perspective camera,
  // whose scale changes with depth.
  double world_per_pixel() const {
    const auto* o = std::get_if<OrthographicCamera>(&c_);
    return o ? o->pixel_size() : 0;
  }
  const CameraFrame& frame() const { return frame_; }
  // Depth along the viewing axis of the point at ray parameter t (the EXR `Z` channel).
  double depth(const Ray& ray, double t) const { return t * dot(ray.direction, -1.0 * frame_.w); }
  // Row-major 4×4 matrix from world to camera space (x right, y up, looking along −z).
  std::array<double, 16> world_to_camera() const;
  // Row-major 4×4 matrix from world to NDC: x, y in [0, 1] across the image (y down), after the
  // division by w (the depth, for the perspective camera; 1 for the orthographic one).
  std::array<double, 16> world_to_ndc() const;

 private:
  std::variant<OrthographicCamera, PerspectiveCamera> c_;
  CameraFrame frame_;
};

// max(1/8, 1/√spp): how far the offset rays go when a pixel holds spp samples.
double differential_scale_for(int samples_per_pixel);

}  // namespace tl
