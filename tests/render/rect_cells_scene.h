// rect_cells_scene.h — scenes whose answer is known: axis-aligned rectangular quad cells, each
// with (s, t) = its unit square ((x − x0)/w, (y − y0)/h) and a constant tensor, seen from above
// by an orthographic camera; the field is the cells' own triangles, so a pixel's tensor is its
// cell's.
#pragma once

#include <memory>
#include <vector>

#include "pipeline/prepared_scene.h"

namespace tl::testing {

struct RectCell {
  double x0, y0, x1, y1;
  SymTensor2 tensor;
};

struct RectCellsScene {
  std::unique_ptr<PreparedScene> prepared;  // through the pipeline stage (assemble_scene)
  const TensorField2* field = nullptr;
  const CellGeometry* cells = nullptr;
  const Camera* camera = nullptr;
  int width, height;

  // `view` = the world rectangle the image shows; `pixels_per_unit` fixes the image size.
  RectCellsScene(const std::vector<RectCell>& rects, double vx0, double vy0, double vx1, double vy1,
                 double pixels_per_unit, std::vector<Ellipsoid> glyph_list = {},
                 bool clip_glyphs = false) {
    StageResults stages;
    uint32_t id = 0;
    for (const RectCell& r : rects) {
      CellMesh m;
      m.cell = id++;
      m.cls = CellClass::kQuad;
      m.parameterization = Parameterization::kQuad;
      m.points = {{r.x0, r.y0}, {r.x1, r.y0}, {r.x1, r.y1}, {r.x0, r.y1}};
      m.st = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
      m.tensors.assign(4, r.tensor);
      m.triangles = {{0, 1, 2}, {0, 2, 3}};
      m.area = (r.x1 - r.x0) * (r.y1 - r.y0);
      m.barycentroid = {0.5 * (r.x0 + r.x1), 0.5 * (r.y0 + r.y1)};
      m.barycentroid_tensor = r.tensor;
      const auto base = static_cast<uint32_t>(stages.field.mesh.points.size());
      for (const Vec2& p : m.points) {
        stages.field.mesh.points.push_back(p);
        stages.field.tensors.push_back(r.tensor);
      }
      stages.field.mesh.triangles.push_back({base, base + 1, base + 2});
      stages.field.mesh.triangles.push_back({base, base + 2, base + 3});
      stages.cells.cells.push_back(m);
    }
    stages.glyphs = std::move(glyph_list);
    width = static_cast<int>(std::lround((vx1 - vx0) * pixels_per_unit));
    height = static_cast<int>(std::lround((vy1 - vy0) * pixels_per_unit));
    SceneDesc d;
    const Vec3 centre{0.5 * (vx0 + vx1), 0.5 * (vy0 + vy1), 0};
    d.camera.eye = centre + Vec3{0, 0, 4};
    d.camera.target = centre;
    d.camera.width = vx1 - vx0;
    d.film.width = width, d.film.height = height;
    if (clip_glyphs) d.glyphs.emplace().placement.fit = GlyphFit::kClip;  // each to its cell
    prepared = assemble_scene(d, std::move(stages));
    field = &prepared->stages.field;
    cells = &prepared->stages.cells;
    camera = &prepared->camera;
  }

  FilmBand render(const std::vector<Layer>& layers, int spp = 1, GlyphStyle style = {},
                  PixelRect window = {}, int tile = 32, Tracer tracer = Tracer::kPackets) const {
    RenderSettings s;
    s.width = width, s.height = height, s.spp = spp, s.window = window;
    s.tile = tile, s.tracer = tracer;
    const std::vector<PreparedLayer> prepared_layers = prepared_without_overlays(layers);
    RenderInputs in = prepared->inputs();
    return render_window({in.scene, in.field, in.locator, in.camera, prepared_layers, 1.0, style},
                         s);
  }

  // The pixel whose centre sees world point (x, y).
  void pixel_of(double x, double y, int& px, int& py) const {
    const RayWithDifferentials r = camera->generate(0.5, 0.5);
    const double pixel = r.dx.origin.x - r.ray.origin.x;
    px = static_cast<int>(std::floor((x - r.ray.origin.x) / pixel + 0.5));
    py = static_cast<int>(std::floor((r.ray.origin.y - y) / pixel + 0.5));
  }
};

}  // namespace tl::testing
