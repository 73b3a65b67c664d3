#include "pipeline/prepared_scene.h"

#include <fmt/core.h>
#include <algorithm>
#include <filesystem>
#include <optional>
#include <unordered_map>

#include "core/check.h"
#include "core/error.h"
#include "core/hash.h"
#include "core/interrupt.h"
#include "core/memory_estimate.h"
#include "field/eigen2.h"
#include "field/geometry2.h"
#include "field/local_origin.h"
#include "glyphs/glyph_placement.h"
#include "phase/phase_setup.h"
#include "phase/subdivided_mesh.h"
#include "pipeline/cache_folder.h"
#include "pipeline/camera_setup.h"
#include "pipeline/color_ranges.h"
#include "pipeline/side_by_side.h"
#include "sources/read_field.h"

namespace tl {
namespace {

void check_limits(const SceneDesc& scene, const Framing& framing, const RenderLimits& limits) {
  const double pixels = static_cast<double>(framing.width) * framing.height;
  const double samples = static_cast<double>(framing.window.width()) * framing.window.height() *
                         (scene.film.spp + (scene.film.spp > 1));
  if (pixels > limits.max_pixels)
    throw InputError(scene.path, "film",
                     fmt::format("the image has {}x{} = {:.3g} pixels, more than the limit {:.3g}",
                                 framing.width, framing.height, pixels, limits.max_pixels),
                     "raise it with --max-pixels, or make the image smaller");
  if (samples > limits.max_samples)
    throw InputError(scene.path, "film.spp",
                     fmt::format("{:.3g} samples to trace, more than the limit {:.3g}", samples,
                                 limits.max_samples),
                     "raise it with --max-samples, or lower spp or the size");
}

// The global phases the layers use, solved once per field for the finest stripes any layer
// asks for at the default framing (the whole domain across the film), no finer than the mesh
// carries (phase/phase_setup.h); Eq. 4 levels are whole multiples of it.
// Eq. 5 goes into the solve (the frequency scaled by the mapped eigenvalue per vertex) when
// every layer using that phase asks for it with the same mapping; otherwise the phase is
// even and eigenvalue layers scale their levels instead (frequency.h).
struct PhaseRequest {
  double wanted_px[2] = {0, 0};  // minor, major: the finest period_px asked; 0: none
  bool eq5[2] = {true, true};
  std::optional<EigenvalueMapping> mapping[2];
};

using PhaseSetups = std::array<std::optional<PhaseSetup>, 2>;  // minor, major

PhaseRequest phase_request(const std::vector<Layer>& layers) {
  PhaseRequest r;
  for (const Layer& l : layers) {
    const GlobalPhaseUse use = global_phase_use(l);
    for (int k = 0; k < 2; ++k) {
      if (use.period_px[k] <= 0) continue;
      r.wanted_px[k] =
          r.wanted_px[k] == 0 ? use.period_px[k] : std::min(r.wanted_px[k], use.period_px[k]);
      const bool same = !r.mapping[k] || (r.mapping[k]->a == use.scale.mapping.a &&
                                          r.mapping[k]->sigma == use.scale.mapping.sigma);
      r.eq5[k] = r.eq5[k] && use.scale.frequency == FrequencyMode::kEigenvalue && same;
      r.mapping[k] = use.scale.mapping;
    }
  }
  return r;
}

// A film pixel in world units at the default framing (the domain's longer side across the
// film): what periods in pixels are in the world, for the phases and for period_domain alike.
double default_pixel(const TensorField2& field, const Framing& framing) {
  return bounding_box(field.mesh.points).longer_side() / std::max(framing.width, framing.height);
}

// The setups of the phases `request` asks for ([1]: the major field's stripes; [0]: the
// minor's), refused before any solve when the two solves cannot fit together.
PhaseSetups plan_global_phases(const TensorField2& field, const PhaseRequest& request,
                               const Framing& framing, const SceneDesc& scene) {
  PhaseSetups setup;
  if ((request.wanted_px[0] <= 0 && request.wanted_px[1] <= 0) || field.mesh.points.empty())
    return setup;
  const double pixel = default_pixel(field, framing);
  // The period in world units to 40 bits: a period on paper or on the domain comes back from
  // pixels with a rounding that differs with the film's size, and one phase (one cache file)
  // serves every size. frexp, round and ldexp are exact, the same on every machine.
  const auto world_period = [&](double px) {
    int exponent = 0;
    const double mantissa = std::frexp(px * pixel, &exponent);
    return std::ldexp(std::round(std::ldexp(mantissa, 40)), exponent - 40);
  };
  for (int k = 0; k < 2; ++k)
    if (request.wanted_px[k] > 0)
      setup[k] = phase_setup(field, k == 1 ? EigenField::kMajor : EigenField::kMinor,
                             world_period(request.wanted_px[k]),
                             request.eq5[k] ? request.mapping[k] : std::nullopt,
                             phase_vertex_budget(scene.film.phase_memory_mb));
  // Both solves at once, each on its mesh cut as its period asks (phase_setup.h: 0.7 kB a
  // vertex). A phase on the field's own mesh is in the preparation's estimate already
  // (check_preparation_memory).
  double vertices = 0;
  for (const std::optional<PhaseSetup>& s : setup)
    if (s && s->params.subdivision > 1)
      vertices += static_cast<double>(subdivided_vertex_count(field.mesh, s->params.subdivision));
  check_memory_estimate(kPhaseBytesPerVertex * vertices, scene.path, "layers",
                        fmt::format("solving the stripe phases on {:.0f} vertices", vertices),
                        "lower the film's size, film.phase_memory_mb or the layers' period");
  return setup;
}

// What a render says of a phase whose period the budget raised: a reader sees forks that end
// 2^j stripes at once, and the fix is a number in the scene.
std::string raised_phase_note(const PhaseSetup& s) {
  const int factor = s.stripes_per_fork();
  const double needed_mb = kPhaseBytesPerVertex * static_cast<double>(s.vertices_asked) / 1e6;
  return fmt::format(
      "{} stripes: solved for {}x the period asked, every fork ends {} stripes at once "
      "(the period asked needs {:.3g} M phase vertices, about {:.0f} MB; raise "
      "film.phase_memory_mb to that for one stripe a fork)",
      s.params.field == EigenField::kMajor ? "major" : "minor", factor, factor,
      static_cast<double>(s.vertices_asked) / 1e6, std::ceil(needed_mb / 10) * 10);
}

// The phases of `setup`, read from the cache or solved. `known`: the field's digest, where made.
GlobalPhases solve_global_phases(const TensorField2& field, const PhaseSetups& setup,
                                 const std::optional<FieldDigest>& known,
                                 const PipelineOptions* cache) {
  GlobalPhases phases;
  for (const std::optional<PhaseSetup>& s : setup)
    if (s && s->raised()) phases.notes.push_back(raised_phase_note(*s));
  if (!setup[0] && !setup[1]) return phases;
  const FieldDigest digest = !cache ? FieldDigest{} : known ? *known : digest_field(field);
  // The two solves are independent (same bits whichever runs first): one per core.
  side_by_side(
      [&] {
        if (setup[1]) phases.major = prepare_stripe_phase(field, digest, *setup[1], cache);
      },
      [&] {
        if (setup[0]) phases.minor = prepare_stripe_phase(field, digest, *setup[0], cache);
      });
  return phases;
}

// The domain's width in film pixels, in the pixels the phases take (default_pixel).
double domain_width_px(const TensorField2& field, const Framing& framing) {
  if (field.mesh.points.empty()) return 0;
  const Box2 box = bounding_box(field.mesh.points);
  return (box.hi.x - box.lo.x) / default_pixel(field, framing);
}

// The scene's layers in the field's scale (λ_ref) and the film's (domain_width_px).
std::vector<Layer> resolved_layers(const SceneDesc& scene, const TensorField2& field,
                                   const Framing& framing, double lambda_ref) {
  std::vector<Layer> layers = scene.layers;
  const double domain_px = domain_width_px(field, framing);
  for (Layer& l : layers) set_field_scale(l, lambda_ref), set_film_scale(l, domain_px);
  return layers;
}

}  // namespace

FieldDigest field_digest(const PreparedScene& prepared) {
  return prepared.stages.field_digest ? *prepared.stages.field_digest
                                      : digest_field(prepared.stages.field);
}

std::string render_identity(const PreparedScene& prepared) {
  return prepared.scene.image_hash + "-" + hex64(field_digest(prepared).hash);
}

RenderInputs PreparedScene::inputs() const {
  return {*embree,
          stages.field,
          *locator,
          camera,
          layers,
          field_scale.relative_shear_constant,
          glyph_style,
          phase_major ? &*phase_major : nullptr,
          phase_minor ? &*phase_minor : nullptr,
          glyph_art.get()};
}

namespace {

// How the scene's field file is read: its array, layout, time step and cut.
ReadOptions read_options(const FieldDesc& f) {
  ReadOptions o;
  o.tensor_array = f.array;
  o.components = f.components;
  o.time = f.time;
  if (!f.cut_origin.empty())
    o.cut =
        SolidCut{{f.cut_origin[0], f.cut_origin[1], f.cut_origin[2]},
                 {f.cut_normal[0], f.cut_normal[1], f.cut_normal[2]},
                 f.cut_up.empty() ? Vec3{0, 0, 0} : Vec3{f.cut_up[0], f.cut_up[1], f.cut_up[2]}};
  return o;
}

}  // namespace

TensorField2 load_scene_field(const FieldDesc& field) {
  return field.file.empty() ? make_builtin_field(field.builtin)
                            : read_tensor_field(field.file, read_options(field));
}

namespace {

// Preparing (segmentation, cells, phases, the Embree scene) takes about 1.2 kB a vertex
// (1.4 measured on the default scene's 513² field): refused before it starts if it cannot fit.
void check_preparation_memory(double vertices, const std::string& file, const std::string& place) {
  check_memory_estimate(1.2e3 * vertices, file, place,
                        fmt::format("preparing a field of {:.0f} vertices", vertices),
                        "coarsen the mesh (or the built-in resolution), or cut a smaller part");
}

// Per glyph, the boundary edges of the cell it stands for (fit "clip"; none for a glyph of no
// cell).
std::vector<std::vector<std::array<Vec2, 2>>> glyph_clip_regions(
    const std::vector<Ellipsoid>& glyphs, const CellGeometry& cells) {
  std::unordered_map<uint32_t, const CellMesh*> by_id;
  for (const CellMesh& c : cells.cells) by_id[c.cell] = &c;
  std::vector<std::vector<std::array<Vec2, 2>>> clips(glyphs.size());
  for (std::size_t i = 0; i < glyphs.size(); ++i)
    if (const auto it = by_id.find(glyphs[i].cell); it != by_id.end())
      clips[i] = cell_boundary_edges(*it->second);
  return clips;
}

// The scene with its camera's points in the field's local coordinates (local_origin.h).
SceneDesc with_local_camera(SceneDesc scene, Vec2 origin) {
  for (std::optional<Vec3>* p : {&scene.camera.eye, &scene.camera.target})
    if (*p) (*p)->x -= origin.x, (*p)->y -= origin.y;
  return scene;
}

}  // namespace

std::unique_ptr<PreparedScene> prepare_scene(const SceneDesc& given, const PipelineOptions& options,
                                             const RenderLimits& limits) {
  if (given.field.file.empty())  // before the built-in field is made (36 s at 8193²)
    check_preparation_memory(builtin_vertex_count(given.field.builtin), given.path,
                             "field.builtin.resolution");
  return prepare_scene(given, load_scene_field(given.field), "", options, limits);
}

std::unique_ptr<PreparedScene> prepare_scene(const SceneDesc& given, TensorField2 field,
                                             const std::string& field_given,
                                             const PipelineOptions& options,
                                             const RenderLimits& limits) {
  const auto run_start = std::filesystem::file_time_type::clock::now();
  StageResults stages;
  stages.field = std::move(field);
  // Everything from here on sees the field near the origin (single precision in Embree and
  // the camera); the files' matrices put the origin back (write_outputs.cpp).
  const Vec2 origin = local_origin(stages.field.mesh);
  translate_points(stages.field.mesh, {-origin.x, -origin.y});
  const SceneDesc scene = with_local_camera(given, origin);
  check_preparation_memory(static_cast<double>(stages.field.mesh.points.size()), given.path,
                           "field");
  // The crop and the limits are checked before any long work (bands keep memory bounded
  // whatever the size, but time grows with it).
  const Framing framing = frame_scene(scene, stages.field);
  check_limits(scene, framing, limits);
  // The scale first: a field with no stress level is refused here, before a segmentation that
  // can take minutes (and a cache file nothing can use); the phases' Eq. 5 mapping needs it.
  stages.scale = resolve_field_scale(stages.field, scene.field.scale);
  // The phases need the field, its scale and the framing, not the cells: planned (and refused
  // when they cannot fit) before the long work, solved beside it.
  const PhaseSetups phase_setups = plan_global_phases(
      stages.field,
      phase_request(resolved_layers(scene, stages.field, framing, stages.scale->lambda_ref)),
      framing, scene);
  // The segmentation and the cells (read from the cache, 70 ms at 513²; or made: 2 s there,
  // minutes on large fields, one core) beside the point locator (60 ms) and the phases (read,
  // 50 ms; or solved, 0.4 s: the first picture of a field waits for the longer of the two).
  const FieldDigest digest = digest_field(stages.field);  // both sides' cache keys
  CachedStages cached;
  side_by_side(
      [&] {
        // The segmentation decides on the field in this same scale (segmentation.h).
        SegmentationParams segmentation = scene.segmentation;
        segmentation.scale = scene.field.scale;
        cached = prepare_segmentation(stages.field, digest, segmentation, options);
        TL_CHECK(cached.segmentation->scale == *stages.scale,
                 "the segmentation and the encodings use one field scale");
        prepare_cells(cached, stages.field, scene.cells, options);
      },
      [&] {
        stages.locator = std::make_unique<PointLocator>(stages.field.mesh);
        stages.phases = solve_global_phases(stages.field, phase_setups, digest, &options);
      });
  stages.segmentation = std::move(*cached.segmentation);
  stages.cells = std::move(*cached.cells);
  stages.field_digest = cached.field_digest;
  stages.segmentation_from_cache = cached.segmentation_from_cache;
  stages.cells_from_cache = cached.cells_from_cache;
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - options.start).count();
  std::unique_ptr<PreparedScene> prepared = assemble_scene(scene, std::move(stages), &options);
  prepared->seconds_prepare = seconds;
  prepared->local_origin = origin;
  prepared->field_given = field_given;
  if (options.use_cache)  // the least recently used files beyond the limit, not this run's
    trim_cache(cache_folder(options), options.cache_limit_bytes, run_start);
  return prepared;
}

std::unique_ptr<PreparedScene> assemble_scene(const SceneDesc& scene, StageResults stages,
                                              const PipelineOptions* cache) {
  const Framing framing = frame_scene(scene, stages.field);
  auto p = std::make_unique<PreparedScene>(scene, std::move(stages), framing.camera);
  const TensorField2& field = p->stages.field;
  if (p->stages.locator) {  // built beside the segmentation, on the field now moved here
    p->locator = std::move(p->stages.locator);
    p->locator->follow_move(field.mesh);
  }
  p->field_scale =
      p->stages.scale ? *p->stages.scale : resolve_field_scale(field, scene.field.scale);
  const double A = p->field_scale.relative_shear_constant;
  const double lambda_ref = p->field_scale.lambda_ref;
  for (const SymTensor2& t : field.tensors) {
    const Eigen2 e = eigen_decompose(t);
    p->largest_relative_shear =
        std::max(p->largest_relative_shear, (e.lambda1 - e.lambda2) / lambda_ref);
  }
  std::vector<Layer> layers = resolved_layers(scene, field, framing, lambda_ref);
  const PhaseRequest phases = phase_request(layers);
  const double domain_px = domain_width_px(field, framing);
  if (scene.glyphs) p->glyph_style = scene.glyphs->style;  // its colour range resolved below
  // The colour ranges (and the point locator, when not built already) beside the global phases
  // (read from the cache or solved): 30 and 50 ms at 513², the phases read. The phase side
  // reads only `phases`, made above; the other side alone touches `layers`.
  side_by_side(
      [&] {
        if (!p->locator) p->locator = std::make_unique<PointLocator>(field.mesh);
        resolve_color_ranges(layers, scene.glyphs ? &p->glyph_style.color : nullptr, field, A);
        for (const Layer& layer : layers) {
          PreparedLayer prepared{layer, nullptr, nullptr};
          if (const auto* topology = std::get_if<TopologyLayer>(&layer.kind))
            prepared.overlay = prepare_topology(*topology, p->stages.segmentation, p->stages.cells);
          if (const auto* lines = std::get_if<TrajectoryLayer>(&layer.kind))
            prepared.trajectories =
                prepare_trajectories(*lines, field, *p->locator, p->stages.segmentation, domain_px);
          p->layers.push_back(std::move(prepared));
        }
      },
      [&] {
        GlobalPhases solved =
            p->stages.phases  // solved beside the segmentation (prepare_scene)
                ? std::move(*p->stages.phases)
                : solve_global_phases(field, plan_global_phases(field, phases, framing, p->scene),
                                      p->stages.field_digest, cache);
        p->phase_major = std::move(solved.major), p->phase_minor = std::move(solved.minor);
        p->phase_notes = std::move(solved.notes);
      });

  if (p->stages.glyphs) {
    p->glyphs = *p->stages.glyphs;
  } else if (scene.glyphs) {
    GlyphPlacementParams placement = scene.glyphs->placement;
    placement.mapping.lambda_ref = lambda_ref;
    GlyphPlacementStats stats;
    p->glyphs = place_glyphs(field, *p->locator, p->stages.cells, placement, &stats);
    p->glyph_scale = stats.scale;
    p->glyphs_shrunk = stats.shrunk;
    p->glyphs_clipped = stats.clipped;
  }
  if (scene.glyphs && scene.glyphs->placement.fit == GlyphFit::kClip)  // given glyphs too
    p->glyph_clips = glyph_clip_regions(p->glyphs, p->stages.cells);
  const bool crosses = scene.glyphs && scene.glyphs->placement.shape == GlyphShape::kCross;
  if (crosses) {
    auto art = std::make_shared<LineArt>(
        cross_glyph_art(p->glyphs, p->glyph_style.cross, default_pixel(field, framing)));
    index_line_art(*art, bounding_box(field.mesh.points));
    p->glyph_art = std::move(art);
  }
  p->embree = std::make_unique<EmbreeScene>(p->stages.cells, crosses ? nullptr : &p->glyphs,
                                            &p->glyph_clips, p->scene.film.embree_kernels);

  RenderSettings& s = p->settings;
  s.width = framing.width;
  s.height = framing.height;
  s.window = framing.window;
  s.spp = scene.film.spp;
  s.seed = scene.film.seed;
  s.tile = scene.film.tile;
  s.tracer = scene.film.tracer;
  s.background = scene.film.background;
  s.band_rows = 64;  // = the EXR tile size
  s.cancel = &interrupt_flag();

  p->blur = scene.post.blur;
  p->opacity = scene.post.opacity;
  if (p->blur) resolve_weight_range(p->blur->weight, field, A);
  if (p->opacity) resolve_weight_range(p->opacity->weight, field, A);
  return p;
}

}  // namespace tl
