#include "topology/degenerate_clusters.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "field/eigen2.h"

namespace tl {
namespace {

constexpr double kPi = std::numbers::pi;

// Wraps an angle difference into (−π, π].
double wrap(double d) {
  while (d > kPi) d -= 2 * kPi;
  while (d <= -kPi) d += 2 * kPi;
  return d;
}

struct LoopSample {
  double theta;
  SymTensor2 t;
};

bool sample_loop(const TensorSource& source, Vec2 c, double r, int n,
                 std::vector<LoopSample>& out) {
  out.clear();
  for (int i = 0; i < n; ++i) {
    const double theta = 2 * kPi * i / n;
    const auto t = source.sample(c + r * Vec2{std::cos(theta), std::sin(theta)});
    if (!t || (t->alpha() == 0 && t->beta() == 0)) return false;
    out.push_back({theta, *t});
  }
  return true;
}

// The winding of atan2(β, α) over closed samples; false when a step exceeds π/2.
bool winding_of(const std::vector<LoopSample>& s, int& w) {
  double total = 0;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const SymTensor2& a = s[i].t;
    const SymTensor2& b = s[(i + 1) % s.size()].t;
    const double d = wrap(std::atan2(b.beta(), b.alpha()) - std::atan2(a.beta(), a.alpha()));
    if (std::abs(d) > 0.5 * kPi) return false;
    total += d;
  }
  w = static_cast<int>(std::lround(total / (2 * kPi)));
  return true;
}

}  // namespace

bool winding_index2(const TensorSource& source, Vec2 centre, double radius, int samples, int& w) {
  std::vector<LoopSample> s;
  for (int n = std::max(samples, 8), k = 0; k < 5; ++k, n *= 2) {
    if (!sample_loop(source, centre, radius, n, s)) return false;
    if (winding_of(s, w)) return true;
  }
  return false;
}

namespace {

// The structure a loop around `members` (indices into `search`) shows, or nothing when the loop
// cannot tell (it leaves the domain or meets an isotropic tensor): steps 2 and 3 of the header.
std::optional<DegeneratePoint> loop_structure(const TensorSource& source,
                                              const DegenerateSearch& search,
                                              const std::vector<std::size_t>& members,
                                              const ClusterParams& params, double mean_edge,
                                              const DegenerateParams& degenerate) {
  Vec2 c{0, 0};
  for (std::size_t m : members) c = c + search.points[m].position;
  c = (1.0 / static_cast<double>(members.size())) * c;
  double extent = 0;
  for (std::size_t m : members) extent = std::max(extent, length(search.points[m].position - c));
  const double r = extent + 1.5 * mean_edge;
  int w = 0;
  if (!winding_index2(source, c, r, params.loop_samples, w)) return std::nullopt;
  // A single point stays as it is unless the field around it is a centre (w = 2), which no
  // linearization holds: the case lone points are looped for.
  if (members.size() == 1 && w != 2) return search.points[members[0]];
  std::vector<LoopSample> loop;
  if (!sample_loop(source, c, r, std::max(params.loop_samples, 8), loop)) return std::nullopt;
  // First Fourier mode of α and β on the loop: the structure's linearization.
  double a = 0, b = 0, cc = 0, d = 0;
  for (const LoopSample& s : loop) {
    const double co = std::cos(s.theta), si = std::sin(s.theta);
    a += s.t.alpha() * co, b += s.t.alpha() * si, cc += s.t.beta() * co, d += s.t.beta() * si;
  }
  const double f = 2.0 / (static_cast<double>(loop.size()) * r);
  a *= f, b *= f, cc *= f, d *= f;
  DegeneratePoint p;
  if (w == 1 || w == -1) {
    p = classify_degenerate_point(c, a, b, cc, d, degenerate);
    p.type = w == 1 ? DegenerateType::kWedge : DegenerateType::kTrisector;
  } else {
    p.position = c, p.a = a, p.b = b, p.c = cc, p.d = d, p.delta = a * d - b * cc;
    p.type = w == 2   ? DegenerateType::kCentre
             : w == 0 ? DegenerateType::kCancelled
                      : DegenerateType::kHigherOrder;
  }
  if (w == 2) {
    // The field closer to radial on the loop carries the spokes.
    double major_radial = 0;
    for (const LoopSample& s : loop) {
      const Eigen2 e = eigen_decompose(s.t);
      major_radial += std::abs(dot(e.major, {std::cos(s.theta), std::sin(s.theta)}));
    }
    const EigenField radial = major_radial >= 0.5 * static_cast<double>(loop.size())
                                  ? EigenField::kMajor
                                  : EigenField::kMinor;
    for (int k = 0; k < 4; ++k) {
      DegenerateRay ray;
      ray.angle = 0.5 * kPi * k, ray.field = radial, ray.separatrix = false, ray.spoke = true;
      p.rays.push_back(ray);
    }
  }
  p.index2 = w;
  p.radius = r;
  p.triangle = search.points[members.front()].triangle;
  for (std::size_t m : members) p.members.push_back(search.points[m].position);
  return p;
}

}  // namespace

void merge_degenerate_clusters(const TensorSource& source, DegenerateSearch& search,
                               const ClusterParams& params, double mean_edge,
                               const DegenerateParams& degenerate) {
  if (!params.merge || search.points.empty()) return;
  const double link = params.radius > 0 ? params.radius : 3 * mean_edge;
  const std::size_t n = search.points.size();
  // Single linkage by union–find (n is small: a field has tens of points, not thousands).
  std::vector<std::size_t> root(n);
  for (std::size_t i = 0; i < n; ++i) root[i] = i;
  const auto find = [&](std::size_t i) {
    while (root[i] != i) i = root[i] = root[root[i]];
    return i;
  };
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      if (length(search.points[i].position - search.points[j].position) < link)
        root[std::max(find(i), find(j))] = std::min(find(i), find(j));

  std::vector<DegeneratePoint> out;
  std::vector<bool> done(n, false);
  for (std::size_t i = 0; i < n; ++i) {
    if (done[i]) continue;
    std::vector<std::size_t> members;
    for (std::size_t j = i; j < n; ++j)
      if (find(j) == find(i)) members.push_back(j), done[j] = true;
    // A single point too: its linearization may not be the field's (an isotropic point of
    // higher order on a mesh vertex is found once, as a wedge, by the triangle that holds it).
    if (std::optional<DegeneratePoint> p =
            loop_structure(source, search, members, params, mean_edge, degenerate))
      out.push_back(std::move(*p));
    else
      for (std::size_t m : members) out.push_back(search.points[m]);  // cannot tell: keep them
  }
  search.points = std::move(out);
}

}  // namespace tl
