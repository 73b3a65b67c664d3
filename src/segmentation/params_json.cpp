#include "segmentation/params_json.h"

#include "core/error.h"
#include "core/json_reader.h"

namespace tl {

SegmentationParams read_segmentation_params(const nlohmann::json& j, const std::string& file,
                                            const std::string& path) {
  SegmentationParams p;  // the defaults, overridden key by key
  JsonReader top(j, path, file);
  if (j.is_object() && j.contains("relative_shear_constant"))
    throw InputError(file, (path.empty() ? "" : path + ".") + "relative_shear_constant",
                     "the segmentation no longer has an A of its own: it uses the field's scale "
                     "(lambda_ref and A, in the field's units), the one the images use",
                     "remove it; set \"relative_shear_constant\" in the scene's \"field\" block, "
                     "or --relative-shear-constant on the command line");

  JsonReader r = top.object("refine");
  std::vector<std::string> scalars;
  r.string_list("scalars", scalars, scalar_names());
  if (!scalars.empty()) {
    p.refine.scalars.clear();
    for (const auto& s : scalars) {
      Scalar v;
      parse_scalar(s, v);
      p.refine.scalars.push_back(v);
    }
  }
  r.number("accuracy", p.refine.accuracy, 0, 1e300, true);
  r.number("max_area", p.refine.max_area, 0, 1e300);
  r.number("min_area", p.refine.min_area, 0, 1e300);
  r.number("min_width", p.refine.min_width, 0, 1e300);
  r.number("max_aspect", p.refine.max_aspect, 0, 1e300);
  r.integer("max_iterations", p.refine.max_iterations, 0, 64);
  r.integer("max_cells", p.refine.max_cells, 1, 1'000'000);
  r.boolean("merge", p.refine.merge);
  r.integer("max_merge_rounds", p.refine.max_merge_rounds, 0, 64);
  r.number("min_separation", p.refine.min_separation, 0, 1);
  r.number("sliver_width", p.refine.sliver_width, 0, 1);
  r.finish();

  JsonReader t = top.object("topology");
  t.boolean("trace_parabolic_rays", p.topology.trace_parabolic_rays);
  t.number("join_distance", p.topology.join_distance, 0, 1e300);
  JsonReader tl = t.object("tensorline");
  TensorlineParams& q = p.topology.tensorline;
  tl.number("tolerance", q.tolerance, 0, 1e300);
  tl.number("initial_step", q.initial_step, 0, 1e300);
  tl.number("min_step", q.min_step, 0, 1e300);
  tl.number("max_step", q.max_step, 0, 1e300);
  tl.number("max_length", q.max_length, 0, 1e300);
  tl.integer("max_steps", q.max_steps, 1, TensorlineParams::kHardMaxSteps);
  tl.number("snap_radius", q.snap_radius, 0, 1e300);
  tl.number("closing_radius", q.closing_radius, 0, 1e300);
  tl.number("min_relative_shear", q.min_relative_shear, 0, 2);
  tl.number("max_deviation_degrees", q.max_deviation_degrees, 0.01, 45);
  tl.number("max_start_deviation_degrees", q.max_start_deviation_degrees, 0.01, 90);
  tl.integer("max_tiny_steps", q.max_tiny_steps, 1, TensorlineParams::kHardMaxSteps);
  tl.finish();
  t.finish();

  JsonReader d = top.object("degenerate");
  d.number("unstable_delta", p.topology.degenerate.unstable_delta, 0, 1);
  d.boolean("merge_clusters", p.topology.clusters.merge);
  d.number("cluster_radius", p.topology.clusters.radius, 0, 1e300);
  d.finish();
  top.finish();
  return p;
}

nlohmann::json to_json(const SegmentationParams& p) {
  nlohmann::json scalars = nlohmann::json::array();
  for (Scalar s : p.refine.scalars) scalars.push_back(to_string(s));
  const TensorlineParams& q = p.topology.tensorline;
  return {
      {"refine",
       {{"scalars", scalars},
        {"accuracy", p.refine.accuracy},
        {"max_area", p.refine.max_area},
        {"min_area", p.refine.min_area},
        {"min_width", p.refine.min_width},
        {"max_aspect", p.refine.max_aspect},
        {"max_iterations", p.refine.max_iterations},
        {"max_cells", p.refine.max_cells},
        {"merge", p.refine.merge},
        {"max_merge_rounds", p.refine.max_merge_rounds},
        {"min_separation", p.refine.min_separation},
        {"sliver_width", p.refine.sliver_width}}},
      {"topology",
       {{"trace_parabolic_rays", p.topology.trace_parabolic_rays},
        {"join_distance", p.topology.join_distance},
        {"tensorline",
         {{"tolerance", q.tolerance},
          {"initial_step", q.initial_step},
          {"min_step", q.min_step},
          {"max_step", q.max_step},
          {"max_length", q.max_length},
          {"max_steps", q.max_steps},
          {"snap_radius", q.snap_radius},
          {"closing_radius", q.closing_radius},
          {"min_relative_shear", q.min_relative_shear},
          {"max_deviation_degrees", q.max_deviation_degrees},
          {"max_start_deviation_degrees", q.max_start_deviation_degrees},
          {"max_tiny_steps", q.max_tiny_steps}}}}},
      {"degenerate",
       {{"unstable_delta", p.topology.degenerate.unstable_delta},
        {"merge_clusters", p.topology.clusters.merge},
        {"cluster_radius", p.topology.clusters.radius}}},
  };
}

}  // namespace tl
