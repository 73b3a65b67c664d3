// prepared_scene.h — the pipeline stage: a scene description in, everything the renderer needs
// out. The command line, the render tests and the benchmarks all go through these calls, so
// what is tested and measured is what users run.
//
//   SceneDesc scene = load_scene_file("scenes/default.json");
//   std::unique_ptr<PreparedScene> prepared = prepare_scene(scene, PipelineOptions{});
//   write_outputs(*prepared, {"default.exr", "default.png"}, OutputRun{});  // write_outputs.h
//   FilmBand film = render_window(prepared->inputs(), prepared->settings);  // or in memory
// (examples/minimal.cpp is this sketch compiled and run by CI.)
//
// prepare_scene: the field (built in or read), the limits (checked before any long work), the
// segmentation and cell geometry (from the cache when it holds them), and then assemble_scene.
// assemble_scene: from stages already made (tests with synthetic cells use it directly) —
// colour ranges resolved in a copy of the layers, glyphs placed, the topology overlays
// indexed, the Embree scene built, the camera framed and the render settings filled in.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cells/cell_geometry.h"
#include "field/field_scale.h"
#include "field/point_locator.h"
#include "glyphs/ellipsoid.h"
#include "glyphs/glyph_style.h"
#include "phase/stripe_phase.h"
#include "pipeline/stage_cache.h"
#include "post/scalar_blur.h"
#include "render/embree_scene.h"
#include "render/renderer.h"
#include "scene/scene_desc.h"
#include "segmentation/segmentation.h"

namespace tl {

// Refusals before any long work (the command line's --max-pixels and --max-samples).
struct RenderLimits {
  double max_pixels = 2.2e9;  // of the full image
  double max_samples = 1e11;  // window pixels × (spp + 1)
};

// The global stripe phases of both fields (see PreparedScene::phase_major).
struct GlobalPhases {
  std::optional<StripePhase> major, minor;
  std::vector<std::string> notes;  // what the plan gave up (a period raised by the budget)
};

// What the stages before rendering produced, for assemble_scene.
struct StageResults {
  TensorField2 field;
  Segmentation segmentation;  // may be empty (synthetic cells: no overlay marks)
  CellGeometry cells;
  std::optional<std::vector<Ellipsoid>> glyphs;  // given: used instead of the scene's placement
  std::optional<FieldScale> scale;  // none: resolved from the field and the scene's "field" keys
  std::optional<FieldDigest> field_digest;  // none: made from the field where a cache needs it
  // Of field.mesh, built beside the segmentation (prepare_scene); none: assemble_scene builds it.
  std::unique_ptr<PointLocator> locator;
  // The scene's global phases, solved beside the segmentation (prepare_scene); none:
  // assemble_scene solves them.
  std::optional<GlobalPhases> phases;
  bool segmentation_from_cache = false, cells_from_cache = false;
};

// Holds the field, the cells and what refers into them: built once, never moved.
struct PreparedScene {
  const SceneDesc scene;  // as given (its layers unresolved)
  StageResults stages;
  std::unique_ptr<PointLocator> locator;
  std::vector<Ellipsoid> glyphs;
  double glyph_scale = 0;  // world units per unit of F (Eq. 2); 0: glyphs given, not placed
  int glyphs_shrunk = 0;   // glyphs drawn below that scale to fit their cells (fit "shrink")
  int glyphs_clipped = 0;  // glyphs at that scale cut at their cells' sides (fit "clip")
  // Per glyph, its cell's boundary edges where fit is "clip" (else empty): the Embree scene
  // misses a glyph outside its cell (EllipsoidFrame::clip).
  std::vector<std::vector<std::array<Vec2, 2>>> glyph_clips;
  GlyphStyle glyph_style;
  // Cross glyphs (shape "cross"): the glyphs as line art on the plane, not Embree geometry.
  std::shared_ptr<const LineArt> glyph_art;
  std::vector<PreparedLayer> layers;
  std::unique_ptr<EmbreeScene> embree;
  Camera camera;
  RenderSettings settings;
  // The global stripe phases of both fields, solved when a layer uses global coordinates, for
  // the finest period any layer asks at the default framing, no finer than the mesh carries
  // (phase/phase_setup.h); a layer's Eq. 4 levels are whole multiples of that base.
  std::optional<StripePhase> phase_major, phase_minor;
  std::vector<std::string> phase_notes;  // a period the phase budget raised, said by the render
  std::optional<BlurParams> blur;        // weight ranges resolved
  std::optional<OpacityParams> opacity;
  // λ_ref and A of the field (field_scale.h), in every eigenvalue mapping and τ_R of the scene.
  FieldScale field_scale;
  double seconds_prepare = 0;  // field, segmentation and cells (not the assembly)
  // Empty: the field is the scene's "field" block. Else what the caller gave instead (the
  // Python module's arrays), recorded in the provenance: such a render cannot be made again
  // from its file alone.
  std::string field_given;
  // Where the field's own origin lies: the field, the camera and everything prepared are in
  // local coordinates, the field's minus this (field/local_origin.h); 0 for most fields.
  Vec2 local_origin{0, 0};
  // The largest τ = λ1 − λ2 over the field's points, over λ_ref: below 1e-6 the field is
  // isotropic everywhere and has no principal directions, so the directions that patterns and
  // glyphs draw are arbitrary — the render says so (isotropic_everywhere).
  double largest_relative_shear = 0;
  bool isotropic_everywhere() const { return largest_relative_shear <= 1e-6; }

  PreparedScene(SceneDesc description, StageResults results, Camera cam)
      : scene(std::move(description)), stages(std::move(results)), camera(std::move(cam)) {}
  PreparedScene(const PreparedScene&) = delete;
  PreparedScene& operator=(const PreparedScene&) = delete;

  RenderInputs inputs() const;
};

// The scene's field as its "field" block describes it: the built-in generator, or the file read
// with its array, components, time step and cut (what `info SCENE.json` prints).
TensorField2 load_scene_field(const FieldDesc& field);

std::unique_ptr<PreparedScene> prepare_scene(const SceneDesc& scene, const PipelineOptions& options,
                                             const RenderLimits& limits = {});
// The same with a field the caller made (the Python module's arrays) in place of the scene's
// "field" block (its scale, unit and segmentation keys still apply); `field_given` says what
// it is, for the provenance ("arrays from Python"), and must not be empty.
std::unique_ptr<PreparedScene> prepare_scene(const SceneDesc& scene, TensorField2 field,
                                             const std::string& field_given,
                                             const PipelineOptions& options,
                                             const RenderLimits& limits = {});

// What every output of this render carries (ExrHeader::render_identity): the image's scene
// hash (after overrides, without the crop) and the field's digest, "<16 hex>-<16 hex>". Two
// crops of one image have the same; a changed scene or field file changes it.
std::string render_identity(const PreparedScene& prepared);
// The field's digest: the one the cache keys were made from, or made now (synthetic stages).
FieldDigest field_digest(const PreparedScene& prepared);
// `cache`: where solved stripe phases are kept (null: solved every time).
std::unique_ptr<PreparedScene> assemble_scene(const SceneDesc& scene, StageResults stages,
                                              const PipelineOptions* cache = nullptr);

}  // namespace tl
