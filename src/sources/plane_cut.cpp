#include "sources/plane_cut.h"

#include <tbb/parallel_for.h>
#include <cmath>
#include <cstdlib>

#include "core/error.h"
#include "sources/grid_mesh.h"

namespace tl {

PlaneCut parse_axis_plane(const std::string& text, double h) {
  const auto fail = [&](const std::string& what) {
    throw InputError("", "--plane '" + text + "'", what,
                     "write x=c, y=c or z=c with −h ≤ c ≤ h (h = cube half size), e.g. z=0.5");
  };
  if (text.size() < 3 || text[1] != '=' || (text[0] != 'x' && text[0] != 'y' && text[0] != 'z'))
    fail("expected an axis plane such as z=0.5");
  const char* begin = text.c_str() + 2;
  char* end = nullptr;
  const double c = std::strtod(begin, &end);
  if (end == begin || *end != '\0' || !std::isfinite(c)) fail("the offset is not a number");
  if (std::abs(c) > h) fail("the plane misses the cube");

  PlaneCut cut;
  cut.description = text;
  cut.lower = {-h, -h};
  cut.upper = {h, h};
  switch (text[0]) {
    case 'z':
      cut.frame = {{0, 0, c}, {1, 0, 0}, {0, 1, 0}};
      break;
    case 'y':
      cut.frame = {{0, c, 0}, {1, 0, 0}, {0, 0, 1}};
      break;
    default:
      cut.frame = {{c, 0, 0}, {0, 1, 0}, {0, 0, 1}};
      break;
  }
  return cut;
}

PlaneCut make_plane_cut(Vec3 origin, Vec3 u, Vec3 v) {
  const double lu = length(u), lv = length(v);
  const auto fail = [](const std::string& what) {
    throw InputError("", "--plane-origin/--plane-u/--plane-v", what,
                     "give two non-zero, orthogonal edge vectors of the cut rectangle");
  };
  if (!(lu > 0) || !(lv > 0) || !std::isfinite(lu) || !std::isfinite(lv))
    fail("an edge vector is zero or not finite");
  if (std::abs(dot(u, v)) > 1e-9 * lu * lv) fail("the edge vectors are not orthogonal");
  PlaneCut cut;
  cut.frame = {origin, (1.0 / lu) * u, (1.0 / lv) * v};
  cut.lower = {0, 0};
  cut.upper = {lu, lv};
  cut.description = "rectangle";
  return cut;
}

SymTensor2 in_plane_part(const Stress3& s, const PlaneFrame& f) {
  // σ·e for a symmetric σ.
  const auto apply = [&](Vec3 e) {
    return Vec3{s.xx * e.x + s.xy * e.y + s.xz * e.z, s.xy * e.x + s.yy * e.y + s.yz * e.z,
                s.xz * e.x + s.yz * e.y + s.zz * e.z};
  };
  const Vec3 s1 = apply(f.e1), s2 = apply(f.e2);
  return {dot(f.e1, s1), dot(f.e1, s2), dot(f.e2, s2)};
}

namespace {

std::vector<FieldMetadata> generator_metadata(const CubeLoadCase& c, const PlaneCut& cut) {
  FieldMetadata loads{"tensorloom.loads", {}, 3};  // x, y (on the top face), P
  for (const PointLoad& l : c.loads)
    loads.values.insert(loads.values.end(), {l.x, l.y, l.magnitude});
  const PlaneFrame& f = cut.frame;
  return {
      loads,
      {"tensorloom.poisson", {c.poisson}, 1},
      {"tensorloom.half_size", {c.half_size}, 1},
      {"tensorloom.min_depth", {c.min_depth}, 1},
      {"tensorloom.plane_frame",
       {f.origin.x, f.origin.y, f.origin.z, f.e1.x, f.e1.y, f.e1.z, f.e2.x, f.e2.y, f.e2.z},
       3},
      {"tensorloom.plane_domain", {cut.lower.x, cut.lower.y, cut.upper.x, cut.upper.y}, 2},
  };
}

}  // namespace

TensorField2 sample_plane_cut(const CubeLoadCase& loads, const PlaneCut& cut, int nx, int ny) {
  loads.validate();
  constexpr int kMaxResolution = 16385;  // 2.7·10⁸ vertices; beyond that memory runs out
  if (nx < 2 || ny < 2 || nx > kMaxResolution || ny > kMaxResolution) {
    throw InputError("", "--resolution",
                     "the grid needs 2 to " + std::to_string(kMaxResolution) +
                         " vertices per side, got " + std::to_string(nx) + " × " +
                         std::to_string(ny),
                     "choose e.g. 257");
  }
  const double h = loads.half_size, tol = 1e-9 * h;
  for (Vec2 corner :
       {cut.lower, cut.upper, Vec2{cut.lower.x, cut.upper.y}, Vec2{cut.upper.x, cut.lower.y}}) {
    const Vec3 p = cut.frame.to_world(corner);
    if (std::abs(p.x) > h + tol || std::abs(p.y) > h + tol || std::abs(p.z) > h + tol) {
      throw InputError("", "plane " + cut.description,
                       "the cut rectangle leaves the cube [−h, h]³ at (" + std::to_string(p.x) +
                           ", " + std::to_string(p.y) + ", " + std::to_string(p.z) + ")",
                       "shrink the rectangle or move its origin");
    }
  }

  TensorField2 field;
  field.frame = cut.frame;
  field.origin = "cube load, plane " + cut.description;
  field.metadata = generator_metadata(loads, cut);
  const std::size_t count = static_cast<std::size_t>(nx) * ny;
  field.mesh.points.resize(count);
  field.tensors.resize(count);
  const double dx = (cut.upper.x - cut.lower.x) / (nx - 1);
  const double dy = (cut.upper.y - cut.lower.y) / (ny - 1);
  // Rows are independent; each vertex is written by exactly one task.
  tbb::parallel_for(0, ny, [&](int j) {
    for (int i = 0; i < nx; ++i) {
      // The last row and column hit the far edge exactly, not by accumulated rounding.
      const double x = i == nx - 1 ? cut.upper.x : cut.lower.x + i * dx;
      const double y = j == ny - 1 ? cut.upper.y : cut.lower.y + j * dy;
      const std::size_t k = static_cast<std::size_t>(j) * nx + i;
      field.mesh.points[k] = {x, y};
      field.tensors[k] = in_plane_part(loads.stress_at(cut.frame.to_world({x, y})), cut.frame);
    }
  });
  add_grid_triangles(field.mesh, nx, ny);
  return field;
}

}  // namespace tl
