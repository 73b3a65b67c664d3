// stage_cache.h — the preprocessing every command that needs cells shares: segmentation, then
// cell geometry, each taken from the cache when it holds a good copy and stored there when
// computed (a cache that cannot be written is only a warning).
#pragma once

#include <chrono>
#include <optional>
#include <string>

#include "cells/cell_geometry.h"
#include "phase/phase_setup.h"
#include "phase/stripe_phase.h"
#include "segmentation/cache.h"
#include "segmentation/segmentation.h"

namespace tl {

struct PipelineOptions {
  std::string cache_dir;  // empty: default_cache_dir()
  bool use_cache = true;
  bool progress = false;  // a progress line on stderr (callers pass isatty and not --quiet)
  // The folder is trimmed to this after a run, least recently used files first
  // (cache_folder.h; output.cache_limit_mb).
  double cache_limit_bytes = 500e6;
  std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
};

struct CachedStages {
  std::optional<Segmentation> segmentation;
  std::optional<CellGeometry> cells;
  bool segmentation_from_cache = false, cells_from_cache = false;
  std::string segmentation_key, segmentation_cache_file;
  FieldDigest field_digest;  // the field's share of the keys, for the phases' keys too
};

// The cache folder the options name (the default one when they name none).
std::string cache_folder(const PipelineOptions& options);

CachedStages prepare_segmentation(const TensorField2& field, const SegmentationParams& params,
                                  const PipelineOptions& options);
// The same with the field's digest made once by the caller (digest_field(field)), who needs it
// for the phases too.
CachedStages prepare_segmentation(const TensorField2& field, const FieldDigest& digest,
                                  const SegmentationParams& params, const PipelineOptions& options);
// The stripe phase from the cache when it holds it, else solved and stored (no cache: solved),
// with the setup's F_ref. `digest`: digest_field(field), made once by the caller.
StripePhase prepare_stripe_phase(const TensorField2& field, const FieldDigest& digest,
                                 const PhaseSetup& setup, const PipelineOptions* options);
void prepare_cells(CachedStages& prepared, const TensorField2& field, const CellParams& params,
                   const PipelineOptions& options);

}  // namespace tl
