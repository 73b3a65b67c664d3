// ticks.h — tick values at round numbers for colour bars and scale bars (Heckbert, "Nice
// numbers for graph labels", Graphics Gems, 1990): steps of 1, 2 or 5 × 10^k.
//
// Worked example: the range [0, 0.87] with about 5 ticks. The raw step 0.87 / 4 = 0.2175
// rounds to the nice step 0.2; the ticks are the multiples of 0.2 inside the range: 0, 0.2,
// 0.4, 0.6, 0.8, labelled with one decimal. A range across zero always has a tick at 0 (0 is a
// multiple of every step), which the colour bar marks for signed quantities.
#pragma once

#include <string>
#include <vector>

namespace tl {

struct Ticks {
  std::vector<double> values;  // increasing, inside [lo, hi] (to 1e-9 of the step)
  double step = 0;
  int decimals = 0;  // digits after the point that show the step exactly
};

// 1, 2, 5 or 10 × 10^k: the nearest (`round`) or the smallest not below x (x > 0).
double nice_number(double x, bool round);

// About `target` ticks (at least 2 when hi > lo); a single tick at lo when hi <= lo.
Ticks nice_ticks(double lo, double hi, int target = 5);

// The label of a tick: fixed point with `decimals` digits, U+2212 as the minus sign, zero
// without a sign however it was reached; scientific ("2.5×10⁶") when the magnitude is ≥ 10⁵ or the
// step below 10⁻³.
std::string tick_label(double value, const Ticks& ticks);

}  // namespace tl
