// flip.h — LDR-FLIP, a perceptual difference of two pictures per pixel in [0, 1] (Andersson,
// Nilsson, Akenine-Möller, Oskarsson, Åström, Fairchild, "FLIP: A Difference Evaluator for
// Alternating Images", HPG 2020), implemented from the paper: what a viewer flipping between
// the two at `ppd` pixels per degree would notice.
//
//   1. Colour: both in the opponent space YCxCz (linearised CIELAB), each channel filtered by
//      its contrast sensitivity function — a sum of Gaussians a1·√(π/b1)·exp(−π²x²/b1) +
//      a2·√(π/b2)·exp(−π²x²/b2), x in degrees (Y: 1, 0.0047, 0, 1e-5; Cx: 1, 0.0053, 0, 1e-5;
//      Cz: 34.1, 0.04, 13.5, 0.025), radius ⌈3·√(0.04/(2π²))·ppd⌉ — back to linear RGB, clamped,
//      to CIELAB, Hunt-adjusted (a, b scaled by L/100); the HyAB distance |ΔL| + ‖Δ(a, b)‖ to the
//      power q_c = 0.7, mapped so p_c = 0.4 of the largest (green to blue) goes to p_t = 0.95.
//   2. Features: on (Y + 16)/116, edges (first derivative of a Gaussian, σ = ½·0.082·ppd) and
//      points (second derivative), each kernel's positive weights summing to 1 and negative to
//      −1; ΔE_f = (max(|‖e_r‖ − ‖e_t‖|, |‖p_r‖ − ‖p_t‖|)/√2)^q_f, q_f = 0.5.
//   3. ΔE = ΔE_c^(1 − ΔE_f).
// Borders repeat the edge pixel. All filters are separable (each Gaussian is), so the cost is
// linear in the radius. The default ppd is the paper's: 0.7 m from a 0.7 m wide 3840 px
// screen (67.0).
//
//   std::vector<float> e = flip_errors(reference, test);   // one per pixel
#pragma once

#include <numbers>
#include <vector>

namespace tl {

struct LinearRgbImage {
  int width = 0, height = 0;
  std::vector<float> rgb;  // row-major, 3 per pixel, linear (clamped to [0, 1] by FLIP)
};

inline constexpr double kFlipPixelsPerDegree = 0.7 * (3840 / 0.7) * std::numbers::pi / 180;

// The two must be of one size (checked: InternalError otherwise).
std::vector<float> flip_errors(const LinearRgbImage& reference, const LinearRgbImage& test,
                               double pixels_per_degree = kFlipPixelsPerDegree);

}  // namespace tl
