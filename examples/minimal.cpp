// minimal.cpp — the first file to open: a built-in stress field to an EXR through the
// pipeline's public headers, the way `tensorloom render` does it (src/app/cmd_render.cpp).
//
//   build/examples/minimal out.exr     then open out.exr (colour + data channels)
//
// 1. A scene description: what to render, as plain data (scene/scene_desc.h; a JSON scene
//    file gives the same struct through scene/scene_file.h).
// 2. prepare_scene: the field, its scale, topology and segmentation, the cells and their
//    (s, t), the global stripe phases, the Embree scene and the camera (pipeline/).
// 3. write_outputs: the tiled render, streamed band by band into the EXR (render/, output/).
#include <cstdio>
#include <memory>

#include "core/error.h"
#include "pipeline/prepared_scene.h"
#include "pipeline/write_outputs.h"

int main(int argc, char** argv) {
  const char* out = argc > 1 ? argv[1] : "minimal.exr";

  tl::SceneDesc scene;
  scene.path = "examples/minimal.cpp";     // where errors say the scene came from
  scene.field.builtin.load = "two-point";  // Boussinesq: +P and -P on the cube's top face
  scene.field.builtin.plane = "z=0.5";     // cut half way down
  scene.field.builtin.resolution = "65";   // 65 x 65 vertices
  scene.film.width = 256;                  // the height follows the domain's aspect
  scene.film.spp = 1;
  scene.film.background = {1, 1, 1, 1};
  tl::StripeLayer stripes;  // stripes along the major eigenvector field (Eq. 3, 4)
  stripes.scale.period_px = 6;
  scene.layers = {tl::Layer{stripes}};

  tl::PipelineOptions options;
  options.use_cache = false;  // nothing written but the EXR
  try {
    const std::unique_ptr<tl::PreparedScene> prepared = tl::prepare_scene(scene, options);
    tl::write_outputs(*prepared, {out}, tl::OutputRun{"tensorloom examples/minimal", {}});
    std::printf("%s: %zu cells, %dx%d pixels, lambda_ref %.3g\n", out,
                prepared->stages.cells.cells.size(), prepared->settings.width,
                prepared->settings.height, prepared->field_scale.lambda_ref);
  } catch (const tl::InputError& e) {
    std::fprintf(stderr, "minimal: %s\n", e.what());
    return 2;
  }
  return 0;
}
