// render_fixture.h — a small real scene for renderer tests: the two-point load at 33² vertices,
// segmented and triangulated once per test binary, seen by an orthographic camera from above.
#pragma once

#include <memory>

#include "cells/cell_geometry.h"
#include "render/embree_scene.h"
#include "render/renderer.h"
#include "segmentation/segmentation.h"
#include "sources/builtin_field.h"

namespace tl::testing {

struct SmallScene {
  TensorField2 field;
  Segmentation segmentation;
  CellGeometry cells;
  std::unique_ptr<EmbreeScene> embree;
  std::unique_ptr<PointLocator> locator;
  std::unique_ptr<Camera> camera;
  std::vector<Layer> layers;
  static constexpr int kWidth = 96, kHeight = 80;
  static constexpr double kViewWidth = 2.3;  // world units across the image

  RenderInputs inputs() const { return {*embree, field, *locator, *camera, layers, 1.0}; }
  RenderSettings settings(int spp) const {
    RenderSettings s;
    s.width = kWidth, s.height = kHeight, s.spp = spp, s.seed = 7;
    s.background = {0.1, 0.2, 0.3, 1.0};
    return s;
  }
};

inline const SmallScene& small_scene() {
  static const std::unique_ptr<SmallScene> scene = [] {
    auto s = std::make_unique<SmallScene>();
    BuiltinField b;
    b.resolution = "33";
    s->field = make_builtin_field(b);
    s->segmentation = segment_field(s->field, SegmentationParams{});
    s->cells = build_cell_geometry(s->field, s->segmentation);
    s->embree = std::make_unique<EmbreeScene>(s->cells);
    s->locator = std::make_unique<PointLocator>(s->field.mesh);
    const CameraFrame frame = CameraFrame::look_at({0.01, -0.02, 5}, {0.01, -0.02, 0}, {0, 1, 0});
    s->camera = std::make_unique<Camera>(
        OrthographicCamera(frame, SmallScene::kViewWidth, SmallScene::kWidth, SmallScene::kHeight),
        frame);
    Layer tau_r;
    tau_r.debug.view = DebugView::kTauR;
    Layer stripes;
    stripes.kind = LayerKind::kStripes;
    stripes.stripes.period_px = 6;
    stripes.stripes.background = {0, 0, 0, 0};
    stripes.opacity = 0.8;
    s->layers = {tau_r, stripes};
    return s;
  }();
  return *scene;
}

}  // namespace tl::testing
