// barycentroid.h — the semantic centre of a polygon by interior distance (paper §5.1;
// Rustamov, Lipman & Funkhouser 2009).
//
// 1. Boundary distances d_ij between the polygon's vertices are diffusion distances on the
//    closed boundary curve of length L: with arc-length positions s_i, the eigenfunctions
//    cos(2πks/L), sin(2πks/L) and λ_k = (2πk/L)², t = 1/(8λ_1), keeping the terms with
//    e^(−λ_k t) > 1e-6 (k ≤ 10). The terms are coordinates of an embedding E_i with
//    |E_i − E_j| = d_ij.
// 2. Any interior point x gets P(x) = Σ b_i(x)·E_i with b the mean value coordinates (Hormann
//    & Floater 2006), and the interior distance D(x, y) = |P(x) − P(y)|.
// 3. The barycentroid minimizes the mean interior distance to the boundary,
//    f(x) = Σ_j w_j·|P(x) − E_j| with arc-length weights w_j (half of each edge beside vertex j,
//    over L). A plain mean over the vertices would weight densely sampled parts of the
//    boundary more: measured on a 3×1 rectangle sampled 24 points per side, it has two minima,
//    at x = 0.64 and 2.36, instead of the centre. Evaluated at the candidate points given (the
//    cell's triangle centroids), then refined by Newton's method (derivatives by central
//    differences, steps halved until f falls, never leaving the polygon) from each of the four
//    best candidates — f has more than one minimum in cells around holes or with long arms —
//    and the lowest end kept. The result is always inside: at worst, the best candidate.
//
// Worked example: for a rectangle or a regular polygon the result is the centre (symmetry);
// for an L or U shape it sits in the bend, not in the empty corner the area centroid falls in.
#pragma once

#include <vector>

#include "field/vec.h"

namespace tl {

struct BarycentroidResult {
  Vec2 point;
  double mean_distance = 0;
  int iterations = 0;    // Newton steps over all starts
  bool refined = false;  // the descent improved on its start
};

// `polygon` counter-clockwise (holes are ignored for the distance, but respected by
// `inside`); `candidates` must be inside the polygon (at least one).
BarycentroidResult barycentroid(const std::vector<Vec2>& polygon,
                                const std::vector<Vec2>& candidates,
                                const std::vector<std::vector<Vec2>>& holes = {});

// f(x) of step 3, the quantity the barycentroid minimizes (for tests and plots; the search
// evaluates it without rebuilding the embedding each time).
double mean_interior_distance(const std::vector<Vec2>& polygon, Vec2 x);

// Mean value coordinates of x with respect to the polygon's vertices (sum 1).
std::vector<double> mean_value_coordinates(const std::vector<Vec2>& polygon, Vec2 x);

}  // namespace tl
