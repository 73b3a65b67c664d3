#include "pipeline/camera_setup.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.h"
#include "field/geometry2.h"

namespace tl {

Framing frame_scene(const SceneDesc& scene, const TensorField2& field) {
  const CameraDesc& c = scene.camera;
  const FilmDesc& f = scene.film;
  const Box2 box = bounding_box(field.mesh.points);
  const double x0 = box.lo.x, y0 = box.lo.y, x1 = box.hi.x, y1 = box.hi.y;
  const Vec3 centre{0.5 * (x0 + x1), 0.5 * (y0 + y1), 0};
  const double ex = (x1 - x0) * (1 + 2 * c.margin), ey = (y1 - y0) * (1 + 2 * c.margin);
  const int width = f.width;
  const int height =
      f.height > 0 ? f.height : std::max(1, static_cast<int>(std::lround(width * ey / ex)));
  const double aspect = static_cast<double>(width) / height;
  const Vec3 target = c.target.value_or(centre);
  const double half_fov = 0.5 * c.fov_degrees * std::numbers::pi / 180;
  // Distance at which the framed box fills the view (perspective), or a safe height above
  // the plane (orthographic).
  const double fit = std::max(0.5 * ey, 0.5 * ex / aspect);
  const Vec3 default_eye =
      target + Vec3{0, 0, c.perspective ? fit / std::tan(half_fov) : 2 * std::max(ex, ey) + 1};
  const CameraFrame frame = CameraFrame::look_at(c.eye.value_or(default_eye), target, c.up);
  Framing out{c.perspective ? Camera(PerspectiveCamera(frame, c.fov_degrees, width, height), frame)
                            : Camera(OrthographicCamera(
                                         frame, c.width > 0 ? c.width : std::max(ex, ey * aspect),
                                         width, height),
                                     frame),
              width, height, PixelRect{0, 0, width, height}};
  if (f.crop) {
    const PixelRect& r = *f.crop;
    if (r.x0 >= r.x1 || r.y0 >= r.y1 || r.x1 > width || r.y1 > height)
      throw InputError(scene.path, "film.crop",
                       "the crop [" + std::to_string(r.x0) + ", " + std::to_string(r.y0) + ", " +
                           std::to_string(r.x1) + ", " + std::to_string(r.y1) +
                           "] is not a non-empty part of the " + std::to_string(width) + "x" +
                           std::to_string(height) + " image",
                       "x0 < x1 <= width, y0 < y1 <= height (half-open pixel bounds)");
    out.window = r;
  }
  return out;
}

}  // namespace tl
