// time_steps.h — choosing one time step of a collection (.pvd, XDMF, Exodus).
//
// `wanted` is what the user asked (`--time`, a scene's `field.time`): "" or "last" (the
// default: a result file's last step is the converged or final one), "first", or a time value,
// matched within 1e-9 of the steps' span. Anything else is an error listing the steps.
//
//   pick_time_step({0, 0.5, 1}, "")    → 2     pick_time_step({0, 0.5, 1}, "0.5") → 1
//   pick_time_step({0, 0.5, 1}, "0.7") → InputError "no step at t = 0.7; the steps: 0, 0.5, 1"
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace tl {

std::size_t pick_time_step(const std::vector<double>& times, const std::string& wanted,
                           const std::string& file);

// "time steps 0, 0.5, 1: read t = 1 (the last; choose another with --time)" — the note
// `info` prints (the list is shortened past twelve steps).
std::string time_step_note(const std::vector<double>& times, std::size_t chosen,
                           const std::string& wanted);

}  // namespace tl
