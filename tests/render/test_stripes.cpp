// The stripe layer end to end on a cell whose answer is known: the unit square with
// (s, t) = (x, y), 256 pixels across, so η_s = η_t = 1/256 exactly (Eq. 3) and a period of 8
// pixels is 2^5 = 32 stripes per unit of t (Eq. 4).
#include <gtest/gtest.h>

#include "common/layers.h"

#include <cmath>

#include "common/grid_field.h"
#include "pipeline/prepared_scene.h"
#include "shading/stripe_layer.h"

namespace tl {
namespace {

using testing::as;

// Assembled by the pipeline stage (assemble_scene) from one synthetic quad cell.
struct SquareScene {
  std::unique_ptr<PreparedScene> prepared;

  SquareScene() {
    StageResults stages;
    stages.field = testing::grid_field(2, {0, 0}, {1, 1}, [](Vec2) { return SymTensor2{2, 0, 1}; });
    CellMesh m;
    m.parameterization = Parameterization::kQuad;
    m.points = {{0, 0}, {1, 0}, {1, 1}, {0, 1}};
    m.st = m.points;
    m.tensors.assign(4, SymTensor2{2, 0, 1});
    m.triangles = {{0, 1, 2}, {0, 2, 3}};
    stages.cells.cells.push_back(m);
    SceneDesc d;
    d.camera.eye = Vec3{0.5, 0.5, 3};
    d.camera.target = Vec3{0.5, 0.5, 0};
    d.camera.width = 1.0;
    d.film.width = d.film.height = 256;
    prepared = assemble_scene(d, std::move(stages));
  }

  FilmBand render(const std::vector<Layer>& layers, int spp = 1) const {
    RenderSettings s;
    s.width = s.height = 256;
    s.spp = spp;
    const std::vector<PreparedLayer> prepared_layers = prepared_without_overlays(layers);
    const RenderInputs in = prepared->inputs();
    return render_window({in.scene, in.field, in.locator, in.camera, prepared_layers, 1.0}, s);
  }
};

Layer black_on_white(double period, FrequencyMode mode = FrequencyMode::kEven) {
  Layer l;
  l.kind = StripeLayer{};
  as<StripeLayer>(l).scale.period_px = period;
  as<StripeLayer>(l).scale.frequency = mode;
  as<StripeLayer>(l).color = {0, 0, 0};
  as<StripeLayer>(l).background = {1, 1, 1, 1};
  return l;
}

TEST(StripeLayer, EtaChannelsAreExactForTheOrthographicCamera) {
  const SquareScene scene;
  const FilmBand film = scene.render({black_on_white(8)});
  for (const FilmPixel& p : film.pixels) {
    ASSERT_EQ(p.cell_id, 0u);
    EXPECT_FLOAT_EQ(p.eta_s, 1.0f / 256);
    EXPECT_FLOAT_EQ(p.eta_t, 1.0f / 256);
  }
}

TEST(StripeLayer, EightPixelPeriodGivesThirtyTwoStripesOfFourPixels) {
  const SquareScene scene;
  const FilmBand film = scene.render({black_on_white(8)});
  for (int x : {0, 100, 255}) {
    int runs = 0, dark = 0;
    for (int y = 0; y < 256; ++y) {
      const float r = film.at(x, y).r;
      ASSERT_TRUE(r == 0.0f || r == 1.0f) << "a stripe edge falls inside pixel " << x << "," << y;
      dark += r == 0.0f;
      if (r == 0.0f && (y == 0 || film.at(x, y - 1).r != 0.0f)) ++runs;
    }
    EXPECT_EQ(runs, 32);
    EXPECT_EQ(dark, 128);
  }
  // Lines of constant t are horizontal: every row is uniform.
  for (int y = 0; y < 256; ++y) EXPECT_EQ(film.at(0, y).r, film.at(200, y).r);
}

TEST(StripeLayer, EigenvalueEncodingScalesEtaByTheMappedEigenvalue) {
  const SquareScene scene;
  const Layer layer = black_on_white(8, FrequencyMode::kEigenvalue);
  const FilmBand film = scene.render({layer});
  const double mapped = as<StripeLayer>(layer).scale.mapping(1.0);  // λ2 = 1 everywhere
  for (int y = 0; y < 256; y += 5) {
    const double t = 1 - (y + 0.5) / 256;  // film y grows downwards
    const double coverage = stripe_coverage(t, mapped / 256, 8, 0.5, 1.0);
    EXPECT_NEAR(film.at(17, y).r, 1 - coverage, 1e-6) << y;
  }
  // Fewer stripes than the even frequency: λ̃2 = 1.38 > 1 means expansion.
  int edges = 0;
  for (int y = 1; y < 256; ++y) edges += (film.at(3, y).r < 0.5f) != (film.at(3, y - 1).r < 0.5f);
  EXPECT_LT(edges, 64);
}

TEST(StripePattern, BoxFilterAveragesToTheDutyCycle) {
  for (double duty : {0.25, 0.5, 0.7})
    for (double u : {0.0, 0.13, 3.9}) {
      EXPECT_NEAR(box_filtered_square_wave(u, 1.0, duty), duty, 1e-12);
      EXPECT_NEAR(box_filtered_square_wave(u, 3.0, duty), duty, 1e-12);
    }
  EXPECT_EQ(box_filtered_square_wave(0.2, 0, 0.5), 1.0);
  EXPECT_EQ(box_filtered_square_wave(0.7, 0, 0.5), 0.0);
  EXPECT_NEAR(box_filtered_square_wave(0.5, 0.2, 0.5), 0.5, 1e-12);  // centred on an edge
}

TEST(StripePattern, LevelsBlendWithoutPopping) {
  // Across η where m = −log2(η·period) passes an integer, the coverage changes continuously.
  for (int level : {3, 4, 5}) {
    const double eta_at_level = std::ldexp(1.0, -level) / 8;
    for (double u : {0.01, 0.2, 0.33, 0.77}) {
      const double below = stripe_coverage(u, eta_at_level * (1 + 1e-9), 8, 0.5, 1.0);
      const double above = stripe_coverage(u, eta_at_level * (1 - 1e-9), 8, 0.5, 1.0);
      EXPECT_NEAR(below, above, 1e-6) << level << " " << u;
    }
  }
  // At an exact level the pattern is one set of stripes: 2^5 per unit.
  EXPECT_EQ(stripe_coverage(0.5 / 32 + 0.001, 1.0 / 256, 8, 0.5, 0.0), 0.0);
  EXPECT_EQ(stripe_coverage(0.001, 1.0 / 256, 8, 0.5, 0.0), 1.0);
}

TEST(StripePattern, DegenerateEtaStillGivesAFinitePattern) {
  for (double eta : {0.0, -1.0, double(INFINITY), double(NAN)}) {
    const double c = stripe_coverage(0.3, eta, 8, 0.5, 1.0);
    EXPECT_TRUE(std::isfinite(c));
    EXPECT_GE(c, 0);
    EXPECT_LE(c, 1);
  }
}

}  // namespace
}  // namespace tl
