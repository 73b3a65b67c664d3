// isa_guard.cpp — a tensorloom built for x86-64-v3 (cmake/TensorloomIsa.cmake) stops with a
// message on a CPU without AVX2/FMA, before any of its own code could run an instruction the CPU
// lacks. This file alone is compiled for the x86-64 baseline, and the check runs as an early
// constructor (priority 101, before the program's other static initializers).
#include <unistd.h>

#include <cstring>

namespace {

#if defined(TENSORLOOM_ISA_V3)
[[gnu::constructor(101)]] void refuse_a_cpu_without_x86_64_v3() {
  __builtin_cpu_init();
#if defined(__clang__)
  // clang 14 knows no level names; every CPU with these four has the rest of v3.
  if (__builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
      __builtin_cpu_supports("bmi") && __builtin_cpu_supports("bmi2"))
    return;
#else
  if (__builtin_cpu_supports("x86-64-v3")) return;
#endif
  const char* message =
      "tensorloom: error: this build uses the x86-64-v3 instruction set (AVX2, FMA), which this "
      "CPU lacks; rebuild with `cmake -DTENSORLOOM_ISA=x86-64` (the same images, more slowly)\n";
  const ssize_t written = write(2, message, std::strlen(message));
  (void)written;
  _exit(2);
}
#endif

}  // namespace
