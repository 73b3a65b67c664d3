// check.h — invariants of tensorloom's own code, as opposed to errors in the user's input.
//
// An `InputError` (error.h) is for what a user can cause and fix. A broken invariant of ours (a
// caller passing a parameter its contract rules out, a factorisation of a matrix the code built
// that fails) is a bug: `TL_CHECK(condition, "what must hold")` throws an `InternalError` that
// names the condition, the source place and what was seen, and the command reports it as an
// internal error (exit status 4), never as advice to the user. pbrt-v4's `util/check.h` is the
// model; unlike assert(), the check stays in release builds.
//
//   TL_CHECK(params.period > 0, "the stripe period is a positive length");
//   TL_CHECK_MSG(solver.info() == Eigen::Success, "the phase system is factored",
//                fmt::format("{} unknowns", n));
#pragma once

#include <stdexcept>
#include <string>

namespace tl {

class InternalError : public std::logic_error {
 public:
  InternalError(const char* condition, const char* invariant, const char* file, int line,
                const std::string& seen = {});
};

}  // namespace tl

#define TL_CHECK_MSG(condition, invariant, seen)                                    \
  do {                                                                              \
    if (!(condition))                                                               \
      throw ::tl::InternalError(#condition, invariant, __FILE__, __LINE__, (seen)); \
  } while (false)

#define TL_CHECK(condition, invariant) TL_CHECK_MSG(condition, invariant, std::string())
