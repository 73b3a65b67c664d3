// tensorloom segment — topology, cells and refinement of a field, cached.
//   tensorloom segment [FIELD.vtu] [field options] [--config seg.json] [--json report.json]
//                      [--vtk seg.vtu] [--cells cells.vtu] [--png seg.png] [--cache-dir DIR]
//                      [--no-cache] [--trajectories lines.vtp|lines.csv
//                      [--trajectory-separation F] [--trajectory-fields major|minor|both]]
// Without a file, the field comes from the `tensorloom field` options (built-in loads).
#include <tbb/global_control.h>
#include <unistd.h>

#include <fmt/core.h>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "app/commands.h"
#include "app/field_options.h"
#include "cells/cells_io.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/json_reader.h"
#include "output/segmentation_png.h"
#include "pipeline/cache_folder.h"
#include "pipeline/stage_cache.h"
#include "pipeline/write_outputs.h"
#include "segmentation/cache.h"
#include "segmentation/export.h"
#include "segmentation/params_json.h"
#include "segmentation/trajectories.h"
#include "sources/read_field.h"

namespace tl {

namespace {

// The command's summary: what the segmentation found, its quality, and where the time went
// (`cache_file` non-empty: the segmentation came from it).
void print_summary(const TensorField2& field, const Segmentation& seg, const CellGeometry* cells,
                   const SegmentationQuality& quality, const std::string& cache_file,
                   bool cells_from_cache, double seconds) {
  int wedges = 0, trisectors = 0, centres = 0, unstable = 0, classes[4] = {0, 0, 0, 0},
      separatrices = 0, refinement = 0, merged = 0;
  for (const auto& p : seg.degenerate.points) {
    (p.type == DegenerateType::kWedge       ? wedges
     : p.type == DegenerateType::kTrisector ? trisectors
     : p.type == DegenerateType::kCentre    ? centres
                                            : unstable) += 1;
    merged += !p.members.empty();
  }
  for (const auto& c : seg.cells) classes[static_cast<int>(c.cls)] += 1;
  for (const auto& l : seg.lines)
    (l.origin == LineOrigin::kSeparatrix   ? separatrices
     : l.origin == LineOrigin::kRefinement ? refinement
                                           : unstable) += l.origin == LineOrigin::kBoundary ? 0 : 1;
  fmt::print("{}: {} vertices, {} triangles\n", field.origin, field.mesh.points.size(),
             field.mesh.triangles.size());
  fmt::print("  field scale        {} (every threshold is relative to it)\n",
             describe_field_scale(seg.scale, field.unit));
  fmt::print(
      "  degenerate points  {} wedges, {} trisectors, {} centres, {} unstable or cancelled ({} "
      "merged from clusters); {} higher-dimensional elements\n",
      wedges, trisectors, centres, unstable, merged, seg.degenerate.elements.size());
  fmt::print("  lines              {} separatrices, {} refinement lines\n", separatrices,
             refinement);
  fmt::print("  cells              {} ({} quad, {} boundary, {} degenerate, {} other)\n",
             seg.cells.size(), classes[0], classes[1], classes[2], classes[3]);
  fmt::print(
      "  quality            lines off their field p50 {:.3f}°, p99 {:.3f}°; cells narrower "
      "than {:.0f} % of the domain: {} of {} ({} of {} away from degenerate points)\n",
      quality.all.p50_degrees, quality.all.p99_degrees, 100 * quality.widths.narrow_fraction,
      quality.widths.narrow, quality.widths.cells, quality.widths.narrow_free,
      quality.widths.free_cells);
  if (cells)
    fmt::print(
        "  cell geometry      {} vertices, {} triangles; (s,t): {} quad, {} fallback, {} "
        "none{}\n",
        cells->stats.vertices, cells->stats.triangles, cells->stats.quad, cells->stats.fallback,
        cells->stats.none,
        cells_from_cache ? " (cached)" : fmt::format(" ({:.2f} s)", cells->stats.seconds));
  if (!cache_file.empty())
    fmt::print("  from cache         {} ({:.2f} s)\n", cache_file, seconds);
  else
    fmt::print(
        "  seconds            {:.2f} (topology {:.2f}, arrangement {:.2f}, refinement {:.2f})\n",
        seconds, seg.stats.seconds_topology, seg.stats.seconds_arrangement,
        seg.stats.seconds_refine);
}

template <typename State>
Trajectories trajectories_of(const State& st, const TensorField2& field, const Segmentation& seg) {
  TrajectoryParams p;
  parse_trajectory_fields(st.trajectory_fields, p.fields);  // checked by the option
  p.separation = st.trajectory_separation;
  return trace_trajectories(field, seg, p);
}

}  // namespace

void register_segment_command(CLI::App& app) {
  struct State {
    std::string input, config, json, vtk, cells, png, cache_dir, trajectories;
    double trajectory_separation = TrajectoryParams{}.separation;
    std::string trajectory_fields = "both";
    BuiltinField field;
    FieldScaleParams scale;
    ReadOptions read;
    bool no_cache = false, quiet = false;
    int threads = 0;
  };
  auto st = std::make_shared<State>();
  CLI::App* cmd = app.add_subcommand(
      "segment", "Segment a field into cells (topology, refinement) and report them");
  cmd->add_option("input", st->input,
                  "A field file (.vtk, .vtu, .vtp, .pvtu, .pvd, .xdmf, .exo; default: a built-in "
                  "field from the options below)");
  add_field_options(*cmd, st->field);
  add_field_scale_options(*cmd, st->scale);
  add_read_options(*cmd, st->read);
  cmd->add_option("--config", st->config,
                  "Segmentation parameters (JSON; see src/segmentation/params_json.h)");
  cmd->add_option("--json", st->json,
                  "Write the report (degenerate points, separatrices, cells, timings)");
  cmd->add_option("--vtk", st->vtk,
                  "Write cells, lines and degenerate points as .vtu for ParaView");
  cmd->add_option("--cells", st->cells,
                  "Write the triangulated cells with (s,t), tensors and barycentroids as .vtu");
  cmd->add_option("--png", st->png, "Write a picture of the segmentation");
  cmd->add_option("--trajectories", st->trajectories,
                  "Write evenly spaced principal stress trajectories (.vtp for ParaView, or .csv)");
  cmd->add_option("--trajectory-separation", st->trajectory_separation,
                  "Their spacing, a fraction of the domain width (default 0.04)")
      ->check(CLI::Range(0.00025, 0.5));
  cmd->add_option("--trajectory-fields", st->trajectory_fields, "major, minor or both (default)")
      ->check(CLI::IsMember({"major", "minor", "both"}));
  cmd->add_option("--cache-dir", st->cache_dir,
                  "Where segmentations are cached (default: " + default_cache_dir() + ")");
  cmd->add_flag("--no-cache", st->no_cache, "Neither read nor write the cache");
  cmd->add_option("--threads", st->threads, "Worker threads (0: all cores)")
      ->check(CLI::Range(0, 1024));
  cmd->add_flag("-q,--quiet", st->quiet, "Print nothing on success");
  cmd->callback([st, cmd] {
    check_field_source_options(*cmd, st->input);
    std::vector<std::string> outputs;  // checked before the segmentation, which can be long
    for (const std::string* o : {&st->json, &st->vtk, &st->cells, &st->png, &st->trajectories})
      if (!o->empty()) outputs.push_back(*o);
    check_output_places(outputs);
    if (!st->trajectories.empty()) check_trajectory_file_name(st->trajectories);
    std::unique_ptr<tbb::global_control> threads;
    if (st->threads > 0)
      threads = std::make_unique<tbb::global_control>(tbb::global_control::max_allowed_parallelism,
                                                      st->threads);
    const auto t0 = std::chrono::steady_clock::now();
    const TensorField2 field =
        st->input.empty() ? make_builtin_field(st->field) : read_tensor_field(st->input, st->read);
    SegmentationParams params =
        st->config.empty() ? SegmentationParams{}
                           : read_segmentation_params(parse_json_file(st->config), st->config);
    params.scale = st->scale;

    PipelineOptions options;
    options.cache_dir = st->cache_dir;
    options.use_cache = !st->no_cache;
    options.progress = !st->quiet && ::isatty(2);
    options.start = t0;
    const auto run_start = std::filesystem::file_time_type::clock::now();
    CachedStages prepared = prepare_segmentation(field, params, options);
    const std::optional<Segmentation>& seg = prepared.segmentation;
    const bool from_cache = prepared.segmentation_from_cache;
    const std::string& cache_file = prepared.segmentation_cache_file;
    // The cell geometry (resampling, triangulation, (s,t), barycentroids), cached as well.
    if (!st->cells.empty() || !st->json.empty())
      prepare_cells(prepared, field, CellParams{}, options);
    const std::optional<CellGeometry>& cells = prepared.cells;
    if (options.use_cache) trim_cache(cache_folder(options), options.cache_limit_bytes, run_start);
    const bool cells_from_cache = prepared.cells_from_cache;
    const SegmentationQuality quality = measure_segmentation_quality(field, *seg);
    DeferredCommits commits;  // the outputs take their names together, or none does
    if (!st->json.empty()) {
      nlohmann::json report = segmentation_report(*seg, params, &quality);
      add_cells_to_report(report, *cells);
      const std::string text = report.dump(1) + "\n";
      write_file_atomically(st->json, [&](std::ostream& o) { o << text; });
    }
    if (!st->cells.empty()) write_cells_vtu(*cells, st->cells, seg->scale.relative_shear_constant);
    if (!st->vtk.empty()) write_segmentation_vtu(*seg, st->vtk);
    if (!st->png.empty()) write_segmentation_png(*seg, st->png);
    if (!st->trajectories.empty())
      write_trajectories(trajectories_of(*st, field, *seg), st->trajectories);
    commits.commit();
    if (st->quiet) return;
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    print_summary(field, *seg, cells ? &*cells : nullptr, quality,
                  from_cache ? cache_file : std::string(), cells_from_cache, seconds);
  });
}

}  // namespace tl
