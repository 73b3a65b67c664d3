// render_fixture.h — a small real scene for renderer tests: the two-point load at 33² vertices,
// segmented, triangulated and assembled once per test binary through the pipeline stage
// (assemble_scene, as the command line does), seen by an orthographic camera from above.
#pragma once

#include <memory>

#include "pipeline/prepared_scene.h"
#include "segmentation/segmentation.h"
#include "sources/builtin_field.h"

namespace tl::testing {

struct SmallScene {
  std::unique_ptr<PreparedScene> prepared;
  // The prepared scene's parts, under the names the tests use.
  const TensorField2& field;
  const Segmentation& segmentation;
  const CellGeometry& cells;
  const PointLocator* locator;
  const Camera* camera;
  static constexpr int kWidth = 96, kHeight = 80;
  static constexpr double kViewWidth = 2.3;  // world units across the image

  explicit SmallScene(std::unique_ptr<PreparedScene> p)
      : prepared(std::move(p)),
        field(prepared->stages.field),
        segmentation(prepared->stages.segmentation),
        cells(prepared->stages.cells),
        locator(prepared->locator.get()),
        camera(&prepared->camera) {}

  RenderInputs inputs() const { return prepared->inputs(); }
  RenderSettings settings(int spp) const {
    RenderSettings s = prepared->settings;
    s.spp = spp, s.seed = 7;
    return s;
  }
};

// The scene description of the small scene: τ_R debug colours under translucent stripes.
inline SceneDesc small_scene_desc() {
  SceneDesc d;
  d.field.builtin.resolution = "33";
  d.camera.eye = Vec3{0.01, -0.02, 5};
  d.camera.target = Vec3{0.01, -0.02, 0};
  d.camera.width = SmallScene::kViewWidth;
  d.film.width = SmallScene::kWidth, d.film.height = SmallScene::kHeight;
  d.film.background = {0.1, 0.2, 0.3, 1.0};
  Layer tau_r;
  DebugLayer debug;
  debug.view = DebugView::kTauR;
  tau_r.kind = debug;
  StripeLayer stripes;
  stripes.scale.period_px = 6;
  stripes.background = {0, 0, 0, 0};
  Layer striped;
  striped.kind = stripes;
  striped.opacity = 0.8;
  d.layers = {tau_r, striped};
  return d;
}

inline const SmallScene& small_scene() {
  static const std::unique_ptr<SmallScene> scene = [] {
    const SceneDesc d = small_scene_desc();
    StageResults stages;
    stages.field = make_builtin_field(d.field.builtin);
    stages.segmentation = segment_field(stages.field, d.segmentation);
    stages.cells = build_cell_geometry(stages.field, stages.segmentation, d.cells);
    return std::make_unique<SmallScene>(assemble_scene(d, std::move(stages)));
  }();
  return *scene;
}

}  // namespace tl::testing
