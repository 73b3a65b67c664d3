#include "topology/degenerate_points.h"

#include "field/mesh_metrics.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tl {
namespace {

double g_of(double theta, double a, double b, double c, double d) {
  const double al = a * std::cos(theta) + b * std::sin(theta);
  const double be = c * std::cos(theta) + d * std::sin(theta);
  return be * std::cos(2 * theta) - al * std::sin(2 * theta);
}

// Roots of g on [0, π): g is a trigonometric polynomial of degree 3 with at most 3 roots
// there. Dense sampling brackets them (a double root, the unstable case, can be missed) and
// bisection refines each to machine precision.
std::vector<double> separatrix_roots(double a, double b, double c, double d) {
  constexpr int kSamples = 3600;
  std::vector<double> roots;
  const double step = std::numbers::pi / kSamples;
  double t0 = 0, g0 = g_of(0, a, b, c, d);
  for (int i = 1; i <= kSamples; ++i) {
    const double t1 = i * step, g1 = g_of(t1, a, b, c, d);
    if (g0 == 0) {
      roots.push_back(t0);
    } else if ((g0 < 0) != (g1 < 0) && g1 != 0) {
      double lo = t0, hi = t1, glo = g0;
      for (int k = 0; k < 80 && hi - lo > 1e-16; ++k) {
        const double mid = 0.5 * (lo + hi), gm = g_of(mid, a, b, c, d);
        if ((gm < 0) == (glo < 0))
          lo = mid, glo = gm;
        else
          hi = mid;
      }
      roots.push_back(0.5 * (lo + hi));
    }
    t0 = t1, g0 = g1;
  }
  return roots;
}

}  // namespace

DegeneratePoint classify_degenerate_point(Vec2 position, double a, double b, double c, double d,
                                          const DegenerateParams& params) {
  DegeneratePoint p;
  p.position = position;
  p.a = a, p.b = b, p.c = c, p.d = d;
  p.delta = a * d - b * c;
  const double scale = std::abs(a) + std::abs(b) + std::abs(c) + std::abs(d);
  if (std::abs(p.delta) <= params.unstable_delta * scale * scale)
    p.type = DegenerateType::kUnstable;
  else
    p.type = p.delta > 0 ? DegenerateType::kWedge : DegenerateType::kTrisector;
  p.index2 = p.type == DegenerateType::kWedge ? 1 : p.type == DegenerateType::kTrisector ? -1 : 0;

  for (double theta : separatrix_roots(a, b, c, d)) {
    for (double ray : {theta, theta + std::numbers::pi}) {
      const double al = a * std::cos(ray) + b * std::sin(ray);
      const double be = c * std::cos(ray) + d * std::sin(ray);
      DegenerateRay r;
      r.angle = ray;
      r.field = al * std::cos(2 * ray) + be * std::sin(2 * ray) > 0 ? EigenField::kMajor
                                                                    : EigenField::kMinor;
      const double k = p.delta / (2 * (al * al + be * be)) - 1;
      r.separatrix = k < 0;
      p.rays.push_back(r);
    }
  }
  std::sort(p.rays.begin(), p.rays.end(),
            [](const DegenerateRay& x, const DegenerateRay& y) { return x.angle < y.angle; });
  return p;
}

namespace {

// A point found by one or more triangles (two along an edge, a fan at a vertex).
struct FoundPoint {
  Vec2 position;
  std::vector<uint32_t> triangles;  // ascending
};

// Each point once, with every triangle that found it; `found` sorted by x. In the order of
// their lowest triangles.
std::vector<FoundPoint> merge_found(const std::vector<std::pair<Vec2, uint32_t>>& found,
                                    double merge_radius) {
  std::vector<bool> taken(found.size(), false);
  std::vector<FoundPoint> unique;
  for (std::size_t i = 0; i < found.size(); ++i) {
    if (taken[i]) continue;
    FoundPoint f{found[i].first, {found[i].second}};
    for (std::size_t j = i + 1;
         j < found.size() && found[j].first.x - found[i].first.x <= merge_radius; ++j) {
      if (!taken[j] && length(found[j].first - found[i].first) <= merge_radius) {
        taken[j] = true;
        f.triangles.push_back(found[j].second);
      }
    }
    std::sort(f.triangles.begin(), f.triangles.end());
    unique.push_back(std::move(f));
  }
  std::sort(unique.begin(), unique.end(), [](const FoundPoint& u, const FoundPoint& v) {
    return u.triangles[0] < v.triangles[0];
  });
  return unique;
}

// The point classified by its linearization: the gradients of α and β, area-weighted over the
// triangles that found it. One triangle of several would give the point rays that depend on how
// the mesh is split there, not on the field: a point on a grid line between a triangle and its
// mirror image would lose the mirror symmetry of its separatrices (issue 33).
DegeneratePoint classify_found(const TensorField2& field, const FoundPoint& f,
                               const DegenerateParams& params) {
  const TriMesh2& mesh = field.mesh;
  Vec2 ga{0, 0}, gb{0, 0};
  double weight = 0;
  for (uint32_t ti : f.triangles) {
    const auto& t = mesh.triangles[ti];
    const Vec2 p0 = mesh.points[t[0]], e1 = mesh.points[t[1]] - p0, e2 = mesh.points[t[2]] - p0;
    const double area2 = cross(e1, e2);
    const auto gradient = [&](double f0, double f1, double f2) {
      // ∇f for a linear f with values at the vertices: solve [e1 e2]ᵀ ∇f = (f1 − f0, f2 − f0).
      const double d1 = f1 - f0, d2 = f2 - f0;
      return Vec2{(d1 * e2.y - d2 * e1.y) / area2, (d2 * e1.x - d1 * e2.x) / area2};
    };
    const double w = std::abs(area2);
    ga = ga + w * gradient(field.tensors[t[0]].alpha(), field.tensors[t[1]].alpha(),
                           field.tensors[t[2]].alpha());
    gb = gb + w * gradient(field.tensors[t[0]].beta(), field.tensors[t[1]].beta(),
                           field.tensors[t[2]].beta());
    weight += w;
  }
  ga = (1 / weight) * ga, gb = (1 / weight) * gb;
  DegeneratePoint dp = classify_degenerate_point(f.position, ga.x, ga.y, gb.x, gb.y, params);
  dp.triangle = f.triangles[0];
  return dp;
}

}  // namespace

DegenerateSearch find_degenerate_points(const TensorField2& field, const DegenerateParams& params) {
  const TriMesh2& mesh = field.mesh;
  DegenerateSearch out;
  // The triangles around a point on a shared edge or vertex solve for it separately and agree
  // only to rounding, which for a field stored as float32 is about 1e-6 of h: 1e-3·h merges
  // those copies (so that a cluster's mean does not count one point twice) and nothing a grid
  // could resolve.
  const double merge_radius = 1e-3 * mean_edge_length(mesh);

  std::vector<std::pair<Vec2, uint32_t>> found;  // position, triangle
  std::vector<std::pair<uint32_t, uint32_t>> zero_edges, triangle_edges;
  for (uint32_t ti = 0; ti < mesh.triangles.size(); ++ti) {
    const auto& t = mesh.triangles[ti];
    double al[3], be[3];
    for (int k = 0; k < 3; ++k)
      al[k] = field.tensors[t[k]].alpha(), be[k] = field.tensors[t[k]].beta();
    const bool zero[3] = {al[0] == 0 && be[0] == 0, al[1] == 0 && be[1] == 0,
                          al[2] == 0 && be[2] == 0};
    if (zero[0] && zero[1] && zero[2]) {
      out.elements.push_back({DegenerateElement::Kind::kTriangle, ti, {t[0], t[1], t[2]}});
      for (int k = 0; k < 3; ++k)
        triangle_edges.push_back({std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3])});
      continue;
    }
    for (int k = 0; k < 3; ++k) {
      const int k1 = (k + 1) % 3;
      if (zero[k] && zero[k1]) zero_edges.push_back({std::min(t[k], t[k1]), std::max(t[k], t[k1])});
    }
    // α0 + l1(α1 − α0) + l2(α2 − α0) = 0, and the same for β.
    const double m11 = al[1] - al[0], m12 = al[2] - al[0], m21 = be[1] - be[0], m22 = be[2] - be[0];
    const double det = m11 * m22 - m12 * m21;
    if (det == 0 || !std::isfinite(det)) continue;
    const double l1 = (-al[0] * m22 + m12 * be[0]) / det;
    const double l2 = (-m11 * be[0] + m21 * al[0]) / det;
    const double l0 = 1 - l1 - l2;
    constexpr double kTol = -1e-12;
    if (l0 < kTol || l1 < kTol || l2 < kTol) continue;
    const Vec2 p = l0 * mesh.points[t[0]] + l1 * mesh.points[t[1]] + l2 * mesh.points[t[2]];
    found.push_back({p, ti});
  }

  // Degenerate edges that are not already part of a degenerate triangle: lines of isotropy.
  std::sort(zero_edges.begin(), zero_edges.end());
  zero_edges.erase(std::unique(zero_edges.begin(), zero_edges.end()), zero_edges.end());
  std::sort(triangle_edges.begin(), triangle_edges.end());
  for (const auto& e : zero_edges)
    if (!std::binary_search(triangle_edges.begin(), triangle_edges.end(), e))
      out.elements.push_back({DegenerateElement::Kind::kEdge, 0, {e.first, e.second, e.second}});

  // Merge duplicates from shared edges and vertices: sort by x, compare within the radius.
  std::sort(found.begin(), found.end(), [](const auto& u, const auto& v) {
    return u.first.x < v.first.x || (u.first.x == v.first.x && u.second < v.second);
  });
  for (const FoundPoint& f : merge_found(found, merge_radius))
    out.points.push_back(classify_found(field, f, params));
  return out;
}

}  // namespace tl
