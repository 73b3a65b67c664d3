#include "sources/builtin_field.h"

#include <algorithm>
#include <charconv>
#include <utility>

#include "core/error.h"
#include "core/memory_estimate.h"
#include "sources/cantilever.h"
#include "sources/cube_load.h"
#include "sources/plane_cut.h"

namespace tl {
namespace {

std::vector<double> parse_numbers(const std::string& text, char sep, const std::string& option) {
  std::vector<double> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t end = std::min(text.find(sep, start), text.size());
    double v = 0;
    const char* b = text.data() + start;
    const char* e = text.data() + end;
    const auto [p, ec] = std::from_chars(b, e, v);
    if (ec != std::errc() || p != e)
      throw InputError(
          "", option,
          "'" + text + "' is not a list of numbers separated by '" + std::string(1, sep) + "'", "");
    out.push_back(v);
    start = end + 1;
  }
  return out;
}

Vec3 to_vec3(const std::vector<double>& v, const char* option) {
  if (v.size() != 3)
    throw InputError("", option, "expected three numbers x,y,z",
                     "e.g. " + std::string(option) + " 0,0,0.5");
  return {v[0], v[1], v[2]};
}

// "N" or "NxM" as two whole numbers; (nx, 0) for a single N.
std::pair<int, int> parse_resolution(const std::string& text) {
  int nx = 0, ny = 0;
  const std::size_t x = text.find('x');
  try {
    if (x == std::string::npos) {
      const auto v = parse_numbers(text, ',', "--resolution");
      nx = static_cast<int>(v.at(0));
      if (v.size() != 1 || v[0] != nx) throw std::invalid_argument("");
    } else {
      const auto a = parse_numbers(text.substr(0, x), ',', "--resolution");
      const auto b = parse_numbers(text.substr(x + 1), ',', "--resolution");
      nx = static_cast<int>(a.at(0)), ny = static_cast<int>(b.at(0));
      if (a.size() != 1 || b.size() != 1 || a[0] != nx || b[0] != ny)
        throw std::invalid_argument("");
    }
  } catch (const std::exception&) {
    throw InputError("", "--resolution '" + text + "'", "expected N or NxM (whole numbers)",
                     "e.g. --resolution 257");
  }
  return {nx, ny};
}

// A grid's field (points, tensors, two triangles a cell) and its making take about 150 bytes
// a vertex: estimated before anything is allocated.
void check_grid_memory(int nx, int ny, const std::string& resolution) {
  const double vertices = static_cast<double>(nx) * ny;
  check_memory_estimate(
      150 * vertices, "", "--resolution '" + resolution + "'",
      "a built-in field of " + std::to_string(nx) + "x" + std::to_string(ny) + " vertices",
      "lower the resolution (field.builtin.resolution)");
}

// The grid's vertices along and across: one number N is N × N, or for the cantilever N
// along the beam and as many across as keep the grid square.
std::pair<int, int> grid_size(const BuiltinField& o) {
  auto [nx, ny] = parse_resolution(o.resolution);
  if (ny == 0 && o.load == "cantilever") {
    const Cantilever beam;
    ny = std::max(static_cast<int>((nx - 1) * beam.depth / beam.length) + 1, 2);
  }
  return {nx, ny == 0 ? nx : ny};
}

TensorField2 make_cantilever_field(const BuiltinField& o) {
  Cantilever beam;
  beam.load = o.magnitude;
  const auto [nx, ny] = grid_size(o);
  check_grid_memory(nx, ny, o.resolution);
  return sample_cantilever(beam, nx, ny);
}

}  // namespace

TensorField2 make_builtin_field(const BuiltinField& o) {
  if (o.load == "cantilever") return make_cantilever_field(o);
  CubeLoadCase loads = o.load == "one-point"
                           ? one_point_load(o.magnitude, o.poisson)
                           : two_point_load(o.magnitude, o.poisson, o.half_separation);
  loads.min_depth = o.min_depth;
  if (!o.load_at.empty()) {
    loads.loads.clear();
    for (const std::string& spec : o.load_at) {
      const auto v = parse_numbers(spec, ',', "--load-at");
      if (v.size() != 3)
        throw InputError("", "--load-at '" + spec + "'", "expected x,y,P",
                         "e.g. --load-at -0.5,0,1");
      loads.loads.push_back({v[0], v[1], v[2]});
    }
  }
  PlaneCut cut;
  const bool general = !o.plane_origin.empty() || !o.plane_u.empty() || !o.plane_v.empty();
  if (general) {
    cut = make_plane_cut(to_vec3(o.plane_origin, "--plane-origin"), to_vec3(o.plane_u, "--plane-u"),
                         to_vec3(o.plane_v, "--plane-v"));
  } else {
    cut = parse_axis_plane(o.plane, loads.half_size);
  }
  const auto [nx, ny] = grid_size(o);
  check_grid_memory(nx, ny, o.resolution);
  return sample_plane_cut(loads, cut, nx, ny);
}

double builtin_vertex_count(const BuiltinField& o) {
  const auto [nx, ny] = grid_size(o);
  return static_cast<double>(nx) * ny;
}

}  // namespace tl
