// camera_setup.h — from the scene's camera and film to a Camera and the image size.
//
// The default orthographic camera looks straight down at the domain (world z = 0) and frames
// its bounding box with `margin` of its extent on every side; a film height of 0 follows the
// framed box's aspect ratio. The perspective camera looks from `eye` (default: above the
// centre, far enough to frame the box) at `target` (default: the centre).
#pragma once

#include "field/tensor_field.h"
#include "render/camera.h"
#include "scene/scene_desc.h"

namespace tl {

struct Framing {
  Camera camera;
  int width = 0, height = 0;
  PixelRect window;  // the crop, or the full image
};

// Throws InputError (naming film.crop) for a crop outside the image.
Framing frame_scene(const SceneDesc& scene, const TensorField2& field);

}  // namespace tl
