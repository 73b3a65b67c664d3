// side_by_side.h — two independent steps of the pipeline run at once, on two cores, with the
// errors they throw reported in a fixed order: the first step's error whichever finished
// first, so a scene with two faults always names the same one.
//
//   side_by_side([&] { locator = std::make_unique<PointLocator>(field.mesh); },
//                [&] { phase = prepare_stripe_phase(field, digest, setup, cache); });
//
// The steps must not write what the other reads (each fills its own results); nothing they
// compute depends on which runs first, so the results are the same bits as one after the other.
#pragma once

#include <tbb/parallel_invoke.h>

#include <exception>

namespace tl {

template <typename First, typename Second>
void side_by_side(First&& first, Second&& second) {
  std::exception_ptr first_error, second_error;
  tbb::parallel_invoke(
      [&] {
        try {
          first();
        } catch (...) {
          first_error = std::current_exception();
        }
      },
      [&] {
        try {
          second();
        } catch (...) {
          second_error = std::current_exception();
        }
      });
  if (first_error) std::rethrow_exception(first_error);
  if (second_error) std::rethrow_exception(second_error);
}

}  // namespace tl
