#include "pipeline/stage_cache.h"

#include <fmt/core.h>

#include <cstdio>
#include <filesystem>

#include "cells/cells_io.h"
#include "core/atomic_file.h"
#include "core/check.h"
#include "core/error.h"
#include "core/interrupt.h"
#include "phase/stripe_phase_io.h"
#include "pipeline/cache_folder.h"
#include "segmentation/cache.h"

namespace tl {
namespace {

// The cached result when the cache has a good one (a bad one is reported and ignored), else a
// freshly built one, stored for next time.
template <typename T, typename Load, typename Build, typename Save>
std::optional<T> load_or_build(bool use_cache, const std::string& dir, const std::string& file,
                               bool& from_cache, Load load, Build build, Save save) {
  std::optional<T> value;
  if (use_cache) {
    std::string why;
    value = load(why);
    if (!value && why != "no cache file")
      fmt::print(stderr, "tensorloom: warning: cache {} {}; recomputing\n", file, why);
  }
  from_cache = value.has_value();
  if (value) {
    mark_used(file);  // its time is its last use: the trim keeps what is used
    return value;
  }
  value = build();
  if (use_cache) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    try {
      save(*value);
    } catch (const InputError& e) {
      fmt::print(stderr, "tensorloom: warning: cannot write the cache: {}\n", e.what());
    }
  }
  return value;
}

}  // namespace

std::string cache_folder(const PipelineOptions& o) {
  return o.cache_dir.empty() ? default_cache_dir() : o.cache_dir;
}

CachedStages prepare_segmentation(const TensorField2& field, const SegmentationParams& params,
                                  const PipelineOptions& options) {
  return prepare_segmentation(field, digest_field(field), params, options);
}

CachedStages prepare_segmentation(const TensorField2& field, const FieldDigest& digest,
                                  const SegmentationParams& params,
                                  const PipelineOptions& options) {
  CachedStages p;
  p.field_digest = digest;
  p.segmentation_key = segmentation_cache_key(p.field_digest, params);
  const std::string dir = cache_folder(options);
  // Temporaries of runs killed while they wrote the cache (13 MB each for a phase).
  if (options.use_cache) remove_stale_temporaries(dir);
  p.segmentation_cache_file = dir + "/segmentation-" + p.segmentation_key + ".bin";
  p.segmentation = load_or_build<Segmentation>(
      options.use_cache, dir, p.segmentation_cache_file, p.segmentation_from_cache,
      [&](std::string& why) {
        return load_segmentation(p.segmentation_cache_file, p.segmentation_key, why);
      },
      [&] {
        // Progress on a terminal only: one line, rewritten in place, cleared when done.
        const auto progress = [&](const std::string& what) {
          throw_if_interrupted();
          if (!options.progress) return;
          const double s =
              std::chrono::duration<double>(std::chrono::steady_clock::now() - options.start)
                  .count();
          fmt::print(stderr, "\r\033[K[segment {:6.1f} s] {}", s, what);
          std::fflush(stderr);
        };
        // The callback also polls for an interrupt, so it is installed even when silent.
        Segmentation result = segment_field(field, params, SegmentationProgress(progress));
        if (options.progress) fmt::print(stderr, "\r\033[K");
        return result;
      },
      [&](const Segmentation& s) {
        save_segmentation(s, p.segmentation_cache_file, p.segmentation_key);
      });
  return p;
}

void prepare_cells(CachedStages& p, const TensorField2& field, const CellParams& params,
                   const PipelineOptions& options) {
  const std::string dir = cache_folder(options);
  const std::string key = cell_geometry_cache_key(p.segmentation_key, params);
  const std::string file = dir + "/cells-" + key + ".bin";
  p.cells = load_or_build<CellGeometry>(
      options.use_cache, dir, file, p.cells_from_cache,
      [&](std::string& why) { return load_cell_geometry(file, key, why); },
      [&] { return build_cell_geometry(field, *p.segmentation, params); },
      [&](const CellGeometry& g) { save_cell_geometry(g, file, key); });
}

StripePhase prepare_stripe_phase(const TensorField2& field, const FieldDigest& digest,
                                 const PhaseSetup& setup, const PipelineOptions* options) {
  const StripePhaseParams& params = setup.params;
  StripePhase phase;
  if (!options || !options->use_cache) {
    phase = solve_stripe_phase(field, params);
  } else {
    const std::string dir = cache_folder(*options);
    const std::string key =
        stripe_phase_cache_key(segmentation_cache_key(digest, SegmentationParams{}), params);
    const std::string file = dir + "/phase-" + key + ".bin";
    bool from_cache = false;
    phase = *load_or_build<StripePhase>(
        true, dir, file, from_cache,
        [&](std::string& why) { return load_stripe_phase(file, key, why); },
        [&] { return solve_stripe_phase(field, params); },
        [&](const StripePhase& s) { save_stripe_phase(s, file, key); });
  }
  // A cache file whose triangles are not this field's (cut as asked) is our bug: the key holds
  // the field's digest and the subdivision.
  const auto k = static_cast<std::size_t>(phase.subdivision);
  TL_CHECK(phase.corner_phase.size() == field.mesh.triangles.size() * k * k,
           "one phase triangle per sub-triangle of the field");
  phase.frequency_reference = setup.frequency_reference;  // chosen with the scale, not cached
  return phase;
}

}  // namespace tl
