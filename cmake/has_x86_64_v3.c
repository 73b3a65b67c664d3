/* Exits 0 where the CPU running it has the x86-64-v3 instruction set (TensorloomIsa.cmake). */
int main(void) {
  __builtin_cpu_init();
#if defined(__clang__)
  /* clang 14 knows no level names; every CPU with these four has the rest of v3 (F16C, LZCNT,
     MOVBE). src/app/isa_guard.cpp asks the same. */
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
                 __builtin_cpu_supports("bmi") && __builtin_cpu_supports("bmi2")
             ? 0
             : 1;
#else
  return __builtin_cpu_supports("x86-64-v3") ? 0 : 1;
#endif
}
