// prepare_scene solves the global phases beside the segmentation (they need the field, its
// scale and the framing, not the cells): the phases it gives are those assemble_scene solves
// from the same stages afterwards, bit for bit, for stripes of both fields (one carrying Eq. 5
// and one even).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "pipeline/prepared_scene.h"
#include "scene/scene_file.h"

namespace tl {
namespace {

// A 65² two-point field under stripes of both fields.
SceneDesc two_field_scene() {
  return read_scene(nlohmann::json::parse(R"({
      "field": {"builtin": {"load": "two-point", "resolution": "65"}},
      "film": {"width": 256, "spp": 1},
      "layers": [
        {"type": "stripes", "direction": "major", "period_px": 6, "frequency": "eigenvalue"},
        {"type": "stripes", "direction": "minor", "period_px": 9}]})"),
                    "phases.json");
}

PipelineOptions no_cache() {
  PipelineOptions o;
  o.use_cache = false;
  return o;
}

TEST(PhasesBesideSegmentation, AreThePhasesAssemblySolvesFromTheSameStages) {
  const SceneDesc scene = two_field_scene();
  const std::unique_ptr<PreparedScene> beside = prepare_scene(scene, no_cache());
  ASSERT_TRUE(beside->phase_major && beside->phase_minor);
  EXPECT_TRUE(beside->phase_major->frequency_scaled);  // Eq. 5 in the major field's solve
  EXPECT_FALSE(beside->phase_minor->frequency_scaled);
  StageResults stages;  // the same field (already near the origin), segmentation and cells
  stages.field = beside->stages.field;
  stages.segmentation = beside->stages.segmentation;
  stages.cells = beside->stages.cells;
  stages.scale = beside->field_scale;
  const PipelineOptions options = no_cache();
  const std::unique_ptr<PreparedScene> after =
      assemble_scene(beside->scene, std::move(stages), &options);
  ASSERT_TRUE(after->phase_major && after->phase_minor);
  EXPECT_TRUE(*after->phase_major == *beside->phase_major);
  EXPECT_TRUE(*after->phase_minor == *beside->phase_minor);
  EXPECT_EQ(after->phase_major->frequency_reference, beside->phase_major->frequency_reference);
}

}  // namespace
}  // namespace tl
