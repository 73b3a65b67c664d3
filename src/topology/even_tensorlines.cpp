#include "topology/even_tensorlines.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <stdexcept>

#include "field/bin_grid.h"
#include "field/eigen2.h"

namespace tl {
namespace {

// The segments of the lines drawn so far, filed in square bins of the largest distance asked
// for, so a query looks at the 3 × 3 bins around its point.
class LineIndex {
 public:
  LineIndex(const Box2& domain, double reach)
      : reach_(reach),
        grid_(BinGrid::with_bin_size(domain.lo, domain.hi, reach)),
        bins_(grid_.size()) {}

  void add(const std::vector<Vec2>& points, uint32_t line) {
    for (std::size_t i = 0; i + 1 < points.size(); ++i) {
      const Vec2 a = points[i], b = points[i + 1];
      const uint32_t s = static_cast<uint32_t>(segments_.size());
      segments_.push_back({a, b, line});
      grid_.for_each_bin({std::min(a.x, b.x), std::min(a.y, b.y)},
                         {std::max(a.x, b.x), std::max(a.y, b.y)},
                         [&](std::size_t bin) { bins_[bin].push_back(s); });
    }
  }

  // The distance from p to the nearest segment not of line `skip`, or `reach` when none is
  // nearer (the index sees no farther).
  double distance(Vec2 p, uint32_t skip = UINT32_MAX) const {
    double best = reach_;
    grid_.for_each_bin(
        {p.x - reach_, p.y - reach_}, {p.x + reach_, p.y + reach_}, [&](std::size_t bin) {
          for (uint32_t s : bins_[bin])
            if (segments_[s].line != skip)
              best = std::min(best, distance_to_segment(p, segments_[s].a, segments_[s].b));
        });
    return best;
  }

 private:
  struct Segment {
    Vec2 a, b;
    uint32_t line;
  };
  double reach_;
  BinGrid grid_;
  std::vector<std::vector<uint32_t>> bins_;
  std::vector<Segment> segments_;
};

// The lattice seeds of step 1: spacing d_sep, nearest the domain's centre first (ties by y,
// then x, so the order is a pure function of the domain).
std::vector<Vec2> lattice_seeds(const Box2& domain, double spacing) {
  const Vec2 centre = 0.5 * (domain.lo + domain.hi);
  const int nx = static_cast<int>((domain.hi.x - domain.lo.x) / spacing) + 1;
  const int ny = static_cast<int>((domain.hi.y - domain.lo.y) / spacing) + 1;
  std::vector<Vec2> seeds;
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i)
      seeds.push_back({domain.lo.x + (i + 0.5) * spacing, domain.lo.y + (j + 0.5) * spacing});
  std::stable_sort(seeds.begin(), seeds.end(), [&](Vec2 a, Vec2 b) {
    const double da = length(a - centre), db = length(b - centre);
    if (da != db) return da < db;
    return a.y != b.y ? a.y < b.y : a.x < b.x;
  });
  return seeds;
}

// Points every `step` of arc length along a polyline, with the line's unit normal there.
struct SeedPoint {
  Vec2 p, normal;
};
std::vector<SeedPoint> points_along(const std::vector<Vec2>& line, double step) {
  std::vector<SeedPoint> out;
  double next = 0, walked = 0;
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const Vec2 d = line[i + 1] - line[i];
    const double len = length(d);
    if (!(len > 0)) continue;
    const Vec2 normal{-d.y / len, d.x / len};
    while (next <= walked + len) {
      out.push_back({line[i] + ((next - walked) / len) * d, normal});
      next += step;
    }
    walked += len;
  }
  return out;
}

class EvenSeeder {
 public:
  EvenSeeder(const TensorSource& source, const std::vector<DegeneratePoint>& degenerate,
             const TensorlineParams& tracer, EigenField field, const Box2& domain,
             const EvenTensorlineParams& p)
      : source_(source),
        tracer_(source, degenerate, tracer),
        field_(field),
        p_(p),
        d_sep_(p.separation),
        d_test_(p.test_ratio * p.separation),
        index_(domain, p.separation) {}

  std::vector<Tensorline> run(const Box2& domain) {
    for (const Vec2& seed : lattice_seeds(domain, d_sep_)) {
      if (full()) break;
      if (try_seed(seed)) grow_from_queue();
    }
    return std::move(lines_);
  }

 private:
  const TensorSource& source_;
  TensorlineTracer tracer_;
  EigenField field_;
  EvenTensorlineParams p_;
  double d_sep_, d_test_;
  LineIndex index_;
  std::vector<Tensorline> lines_;
  std::deque<std::size_t> queue_;

  bool full() const { return static_cast<int>(lines_.size()) >= p_.max_lines; }

  // Step 3: the seeds beside every accepted line, in the order the lines were accepted.
  void grow_from_queue() {
    while (!queue_.empty() && !full()) {
      const std::size_t line = queue_.front();
      queue_.pop_front();
      for (const SeedPoint& s : points_along(lines_[line].points, p_.seed_step_ratio * d_sep_))
        for (double side : {1.0, -1.0}) try_seed(s.p + (side * d_sep_) * s.normal);
    }
  }

  // Step 2 for one seed: the line both ways, kept when it is long enough.
  bool try_seed(Vec2 seed) {
    const std::optional<SymTensor2> t = source_.sample(seed);
    if (!t || index_.distance(seed) < d_sep_ * (1 - 1e-9)) return false;
    const Eigen2 e = eigen_decompose(*t);
    const Vec2 dir = field_ == EigenField::kMajor ? e.major : e.minor;
    const auto has_room = [&](Vec2 q) { return index_.distance(q) >= d_test_; };
    Tensorline forward = trimmed(tracer_.trace(seed, dir, field_, -1, has_room));
    Tensorline backward = trimmed(tracer_.trace(seed, -1.0 * dir, field_, -1, has_room));
    Tensorline line;
    line.field = field_;
    line.points.assign(backward.points.rbegin(), backward.points.rend());
    if (!forward.points.empty() && !line.points.empty()) line.points.pop_back();  // the seed
    line.points.insert(line.points.end(), forward.points.begin(), forward.points.end());
    line.stop = forward.stop;
    for (std::size_t i = 0; i + 1 < line.points.size(); ++i)
      line.length += length(line.points[i + 1] - line.points[i]);
    if (line.points.size() < 2 || line.length < p_.min_length_ratio * d_sep_) return false;
    index_.add(line.points, static_cast<uint32_t>(lines_.size()));
    queue_.push_back(lines_.size());
    lines_.push_back(std::move(line));
    return true;
  }

  // A half line as drawn: without the first point inside another line's d_test (the tracer
  // keeps the first point outside its region) and without the degenerate point a captured
  // line appends, so it ends at the capture radius as a separatrix's neighbours do.
  static Tensorline trimmed(Tensorline half) {
    if ((half.stop == StopReason::kLeftRegion || half.stop == StopReason::kDegeneratePoint) &&
        half.points.size() > 1)
      half.points.pop_back();
    return half;
  }
};

}  // namespace

std::vector<Tensorline> evenly_spaced_tensorlines(const TensorSource& source,
                                                  const std::vector<DegeneratePoint>& degenerate,
                                                  const TensorlineParams& tracer, EigenField field,
                                                  const Box2& domain,
                                                  const EvenTensorlineParams& params) {
  if (!(params.separation > 0) || !(params.test_ratio > 0 && params.test_ratio <= 1) ||
      !(params.seed_step_ratio > 0) || domain.empty())
    throw std::invalid_argument("evenly_spaced_tensorlines: separation, ratios or domain invalid");
  const double extent = std::max(domain.hi.x - domain.lo.x, domain.hi.y - domain.lo.y);
  if (extent / params.separation > 4000)
    throw std::invalid_argument("evenly_spaced_tensorlines: separation below 1/4000 of the domain");
  return EvenSeeder(source, degenerate, tracer, field, domain, params).run(domain);
}

double fraction_spaced_within(const std::vector<Tensorline>& lines, double separation, double lo,
                              double hi) {
  Box2 box;
  for (const Tensorline& l : lines)
    for (const Vec2& p : l.points) box.add(p);
  if (box.empty()) return 0;
  LineIndex index(box, 2 * hi * separation);
  for (std::size_t i = 0; i < lines.size(); ++i)
    index.add(lines[i].points, static_cast<uint32_t>(i));
  double inside = 0, total = 0;
  for (std::size_t i = 0; i < lines.size(); ++i)
    for (std::size_t k = 0; k + 1 < lines[i].points.size(); ++k) {
      const Vec2 a = lines[i].points[k], b = lines[i].points[k + 1];
      const double len = length(b - a);
      const double d = index.distance(0.5 * (a + b), static_cast<uint32_t>(i)) / separation;
      total += len;
      if (d >= lo && d <= hi) inside += len;
    }
  return total > 0 ? inside / total : 0;
}

bool any_lines_cross(const std::vector<Tensorline>& lines) {
  struct Seg {
    Vec2 a, b;
    std::size_t line;
  };
  std::vector<Seg> segs;
  Box2 box;
  double longest = 0;
  for (std::size_t i = 0; i < lines.size(); ++i)
    for (std::size_t k = 0; k + 1 < lines[i].points.size(); ++k) {
      segs.push_back({lines[i].points[k], lines[i].points[k + 1], i});
      box.add(lines[i].points[k]), box.add(lines[i].points[k + 1]);
      longest = std::max(longest, length(lines[i].points[k + 1] - lines[i].points[k]));
    }
  if (segs.empty()) return false;
  const BinGrid grid = BinGrid::with_bin_size(
      box.lo, box.hi, std::max(longest, 1e-3 * std::max(box.hi.x - box.lo.x, box.hi.y - box.lo.y)));
  std::vector<std::vector<uint32_t>> bins(grid.size());
  for (uint32_t s = 0; s < segs.size(); ++s) bins[grid.bin_of(segs[s].a)].push_back(s);
  for (const Seg& s : segs) {
    const Vec2 lo{std::min(s.a.x, s.b.x) - longest, std::min(s.a.y, s.b.y) - longest},
        hi{std::max(s.a.x, s.b.x) + longest, std::max(s.a.y, s.b.y) + longest};
    bool crossed = false;
    grid.for_each_bin(lo, hi, [&](std::size_t bin) {
      for (uint32_t o : bins[bin]) {
        const Seg& t = segs[o];
        if (t.line == s.line) continue;
        // Proper crossing: each segment's ends strictly on both sides of the other.
        const double d1 = cross(s.b - s.a, t.a - s.a), d2 = cross(s.b - s.a, t.b - s.a);
        const double d3 = cross(t.b - t.a, s.a - t.a), d4 = cross(t.b - t.a, s.b - t.a);
        if (d1 * d2 < 0 && d3 * d4 < 0) crossed = true;
      }
    });
    if (crossed) return true;
  }
  return false;
}

}  // namespace tl
