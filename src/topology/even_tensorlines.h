// even_tensorlines.h — evenly spaced tensorlines of one eigenvector field: the principal stress
// trajectories of an engineering drawing, by Jobard & Lefer's seeding ("Creating evenly-spaced
// streamlines of arbitrary density", 1997) on the tracer the segmentation uses (tensorline.h).
//
//   1. Seeds on a lattice of spacing d_sep over the domain, nearest the domain's centre first,
//   start
//      a line where no line is yet within d_sep (the first seed, and every region the lines
//      below do not reach: a part cut off by an isotropic zone or a degenerate point).
//   2. A line is traced both ways from its seed and stops, besides the tracer's own stops (the
//      boundary, the capture radius of a degenerate point, isotropy, a closed orbit), where it
//      comes closer than d_test = test_ratio · d_sep to a line already drawn. A line shorter
//      than min_length_ratio · d_sep is dropped.
//   3. Every accepted line offers seeds at d_sep on both sides of its points, every
//      seed_step_ratio · d_sep of its length, taken in order (a queue: lines are grown outward
//      from the first one, so neighbours are parallel); a seed is used when no line is within
//      d_sep of it.
// Lines of one field never cross (their field has one direction everywhere but at degenerate
// points, and they end at a capture radius before one); neighbours keep between d_test and
// about 2·d_sep apart, as a seed at d_sep from one line fits wherever the gap grows past
// 2·d_sep.
//
// Why tensorlines and not the global phase's iso-lines (Knöppel's polyline extraction): a
// trajectory is an integral line of the field, exact to the tracer's tolerance (the
// segmentation's lines measure p99 0.3°), while a phase iso-line is as straight as the phase
// solve's smoothing (it bends off the field near forks, where the phase spreads its
// singularities), and it needs the phase solved; the lines here need only the field and its
// degenerate points.
//
// Worked example: in T = diag(2, 1) on the unit square (major field along x) with d_sep = 0.1,
// the major trajectories are the horizontal lines y = 0.5 ± 0.1·k, 0.1 apart, each from x = 0 to
// x = 1; the minor ones the vertical lines x = 0.5 ± 0.1·k.
#pragma once

#include <vector>

#include "field/geometry2.h"
#include "topology/tensorline.h"

namespace tl {

struct EvenTensorlineParams {
  double separation = 0;         // d_sep, a length in the field's units (> 0)
  double test_ratio = 0.5;       // d_test / d_sep, in (0, 1]
  double min_length_ratio = 1;   // a line shorter than this · d_sep is dropped
  double seed_step_ratio = 0.5;  // seeds along a line every this · d_sep
  int max_lines = 20000;         // the most lines of one field (a bound for tiny separations)
};

// The trajectories of `field` over the domain of `source` (its bounding box `domain`), with
// the degenerate points the tracer stops at (their capture radius: the tracer's snap radius).
// Deterministic: the same inputs give the same lines in the same order.
std::vector<Tensorline> evenly_spaced_tensorlines(const TensorSource& source,
                                                  const std::vector<DegeneratePoint>& degenerate,
                                                  const TensorlineParams& tracer, EigenField field,
                                                  const Box2& domain,
                                                  const EvenTensorlineParams& params);

// How evenly lines are spaced: the fraction of their length whose nearest other line lies
// within [lo, hi] · d_sep (probed at every segment's midpoint, weighted by length; a probe with
// no other line within 2·hi·d_sep counts as outside).
double fraction_spaced_within(const std::vector<Tensorline>& lines, double separation, double lo,
                              double hi);

// Whether any two of the lines cross (a proper intersection of two of their segments).
bool any_lines_cross(const std::vector<Tensorline>& lines);

}  // namespace tl
