// The channels an EXR holds only on request. trajectory.id (film.h's extra channels): written
// only for a scene that draws trajectories, read back as rendered, and every pixel it names lies
// on that trajectory — its centre within half the line's width (and half a pixel) of the line's
// own polyline, traced again here by segmentation/trajectories.h as `segment --trajectories`
// does. Scalar channels (film.scalar_channels): the engineers' scalars of each pixel, read with
// OpenEXR itself, against their formulas on the pixel's own λ1 and λ2 channels.
#include <gtest/gtest.h>

#include <OpenEXR/ImfChannelList.h>
#include <OpenEXR/ImfFrameBuffer.h>
#include <OpenEXR/ImfHeader.h>
#include <OpenEXR/ImfInputFile.h>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

#include "core/error.h"
#include "field/geometry2.h"
#include "output/exr_reader.h"
#include "pipeline/write_outputs.h"
#include "scene/scene_file.h"
#include "segmentation/trajectories.h"
#include "shading/color_map.h"

namespace fs = std::filesystem;

namespace tl {
namespace {

fs::path scene_file(const std::string& layers) {
  const fs::path dir = fs::absolute("trajectory_channel_work");
  fs::create_directories(dir);
  const fs::path file = dir / (std::to_string(layers.size()) + ".json");
  std::ofstream(file) << R"({"field": {"builtin": {"resolution": "65"}},
      "camera": {"type": "orthographic"}, "film": {"width": 160, "spp": 1}, "layers": )"
                      << layers << "}";
  return file;
}

FilmBand read_all(const fs::path& exr, ExrHeader& header) {
  ExrReader r(exr.string());
  header = r.header();
  FilmBand band;
  band.rect = header.window;
  r.read_band(band);
  return band;
}

std::unique_ptr<PreparedScene> prepared_from(const fs::path& file,
                                             const std::vector<std::string>& overrides = {}) {
  PipelineOptions options;
  options.use_cache = false;
  return prepare_scene(load_scene_file(file.string(), overrides), options);
}

// The render as an EXR next to its scene, read back whole.
FilmBand exr_of(const PreparedScene& prepared, const fs::path& exr, ExrHeader& header) {
  OutputRun run;
  run.software = "test";
  write_outputs(prepared, {exr.string()}, run);
  return read_all(exr, header);
}

TEST(TrajectoryChannel, NamesTheLineDrawnAtEachPixel) {
  const fs::path file = scene_file(
      R"([{"type": "trajectories", "separation": 0.08, "line_width_px": 3, "direction": "major"}])");
  const auto prepared = prepared_from(file);
  ExrHeader h;
  const FilmBand film = exr_of(*prepared, file.parent_path() / "lines.exr", h);
  ASSERT_EQ(h.extra_channels, std::vector<std::string>{"trajectory.id"});
  // The same lines, traced as the layer traces them.
  TrajectoryParams params;
  params.fields = {EigenField::kMajor};
  params.separation = 0.08;
  const Trajectories lines =
      trace_trajectories(prepared->stages.field, prepared->stages.segmentation, params);
  const double pixel = prepared->camera.world_per_pixel();
  ASSERT_GT(pixel, 0);
  const std::array<double, 16> m = prepared->camera.world_to_ndc();
  std::set<uint32_t> seen;
  int named = 0;
  for (int y = h.window.y0; y < h.window.y1; ++y)
    for (int x = h.window.x0; x < h.window.x1; ++x) {
      const FilmPixel& p = film.at(x, y);
      if (p.trajectory_id == kNoCell) continue;
      ASSERT_LT(p.trajectory_id, lines.lines.size());
      // The pixel centre in the plane: the inverse of the orthographic world_to_ndc (no shear).
      const double u = (x + 0.5) / h.width, v = (y + 0.5) / h.height;
      const Vec2 at{(u - m[3]) / m[0], (v - m[7]) / m[5]};
      EXPECT_LE(distance_to_polyline(at, lines.lines[p.trajectory_id].points), 2.0 * pixel)
          << x << "," << y << " id " << p.trajectory_id;
      EXPECT_GE(p.a, 0.4f) << x << "," << y;  // the line covers the pixel
      seen.insert(p.trajectory_id), ++named;
    }
  EXPECT_GT(named, 500);
  EXPECT_GE(seen.size(), lines.lines.size() * 9 / 10);  // nearly every line shows somewhere
}

TEST(TrajectoryChannel, LinesColouredByAScalarShowItsValueWhereTheyLie) {
  // von Mises through the grey map on [0, 0.4]: at the middle of a line (fully covered, so the
  // colour is the line's) the colour is the map at the von Mises of the nearest segment's
  // midpoint (a segment is drawn in one colour), within half a colour level (1/126).
  const fs::path file = scene_file(
      R"([{"type": "trajectories", "separation": 0.08, "line_width_px": 4,
           "color": {"scalar": "von_mises", "map": "gray", "range": [0, 0.4]}}])");
  const auto prepared = prepared_from(file);
  const FilmBand film = render_to_memory(*prepared);
  TrajectoryParams params;
  params.separation = 0.08;
  const TensorField2& field = prepared->stages.field;
  const Trajectories lines = trace_trajectories(field, prepared->stages.segmentation, params);
  const MeshTensorSource source(field);
  const std::array<double, 16> m = prepared->camera.world_to_ndc();
  const auto map_at = [](double x) { return evaluate(ColorMap::kGray, std::clamp(x, 0.0, 1.0)).g; };
  int checked = 0;
  for (int y = film.rect.y0; y < film.rect.y1; ++y)
    for (int x = film.rect.x0; x < film.rect.x1; ++x) {
      const FilmPixel& p = film.at(x, y);
      if (p.trajectory_id == kNoCell || p.a < 0.999f) continue;
      const Vec2 at{((x + 0.5) / film.rect.width() - m[3]) / m[0],
                    ((y + 0.5) / film.rect.height() - m[7]) / m[5]};
      const std::vector<Vec2>& pts = lines.lines.at(p.trajectory_id).points;
      std::size_t nearest = 0;
      for (std::size_t k = 0; k + 1 < pts.size(); ++k)
        if (distance_to_segment(at, pts[k], pts[k + 1]) <
            distance_to_segment(at, pts[nearest], pts[nearest + 1]))
          nearest = k;
      // At a vertex the pixel may show either neighbouring segment: the best of the three.
      double best = 1;
      for (std::size_t k = nearest > 0 ? nearest - 1 : 0; k <= nearest + 1 && k + 1 < pts.size();
           ++k) {
        const SymTensor2 t = *source.sample(0.5 * (pts[k] + pts[k + 1]));
        const double v = scalar_value(Scalar::kVonMises, t, 1.0) / 0.4;
        const double slack = std::max(std::abs(map_at(v + 1.0 / 126) - map_at(v)),
                                      std::abs(map_at(v - 1.0 / 126) - map_at(v)));
        best = std::min(best, std::max(0.0, std::abs(p.g - map_at(v)) - slack));
      }
      EXPECT_LE(best, 1e-5) << x << "," << y << " line " << p.trajectory_id;
      ++checked;
    }
  EXPECT_GT(checked, 200);
}

TEST(TrajectoryChannel, OnlyInTheExrsOfScenesThatDrawTrajectories) {
  const fs::path file = scene_file(R"([{"preset": "stripe-major"}])");
  ExrHeader h;
  exr_of(*prepared_from(file), file.parent_path() / "stripes.exr", h);
  EXPECT_TRUE(h.extra_channels.empty());
}

// One float channel of an EXR, read by OpenEXR (the data window, row by row).
std::vector<float> read_channel(const fs::path& exr, const char* name, int& width, int& height) {
  Imf::InputFile in(exr.string().c_str());
  const Imath::Box2i w = in.header().dataWindow();
  width = w.max.x - w.min.x + 1, height = w.max.y - w.min.y + 1;
  std::vector<float> out(static_cast<std::size_t>(width) * height);
  Imf::FrameBuffer fb;
  char* base =
      reinterpret_cast<char*>(out.data()) -
      (static_cast<std::ptrdiff_t>(w.min.x) + static_cast<std::ptrdiff_t>(w.min.y) * width) *
          static_cast<std::ptrdiff_t>(sizeof(float));
  fb.insert(name, Imf::Slice(Imf::FLOAT, base, sizeof(float), sizeof(float) * width));
  in.setFrameBuffer(fb);
  in.readPixels(w.min.y, w.max.y);
  return out;
}

TEST(ScalarChannels, AreTheirFormulasOfEachPixelsEigenvalues) {
  const fs::path file = scene_file(R"([{"preset": "stripe-major"}])");
  const auto prepared = prepared_from(
      file, {"film.scalar_channels=[\"von_mises\",\"max_abs_principal\",\"hydrostatic\"]"});
  const fs::path exr = file.parent_path() / "scalars.exr";
  ExrHeader h;
  exr_of(*prepared, exr, h);
  EXPECT_EQ(h.scalar_channels, (std::vector<Scalar>{Scalar::kVonMises, Scalar::kMaxAbsPrincipal,
                                                    Scalar::kHydrostatic}));
  int w = 0, hh = 0;
  const std::vector<float> l1 = read_channel(exr, "lambda1", w, hh),
                           l2 = read_channel(exr, "lambda2", w, hh),
                           vm = read_channel(exr, "von_mises", w, hh),
                           ma = read_channel(exr, "max_abs_principal", w, hh),
                           hy = read_channel(exr, "hydrostatic", w, hh);
  int compressed = 0;
  for (std::size_t i = 0; i < l1.size(); ++i) {
    const double a = l1[i], b = l2[i];
    const double tol = 1e-6 * (std::abs(a) + std::abs(b)) + 1e-30;
    EXPECT_NEAR(vm[i], std::sqrt(a * a - a * b + b * b), tol) << i;
    EXPECT_NEAR(ma[i], std::abs(a) >= std::abs(b) ? a : b, tol) << i;
    EXPECT_NEAR(hy[i], 0.5 * (a + b), tol) << i;
    compressed += ma[i] < 0;
  }
  EXPECT_GT(compressed, 100);  // the two-point load pushes at one end: signs are kept
  EXPECT_THROW(load_scene_file(file.string(), {"film.scalar_channels=[\"tauR\"]"}), InputError);
}

}  // namespace
}  // namespace tl
