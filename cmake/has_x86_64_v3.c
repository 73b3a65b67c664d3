/* Exits 0 where the CPU running it has the x86-64-v3 instruction set (TensorloomIsa.cmake). */
int main(void) {
  __builtin_cpu_init();
  return __builtin_cpu_supports("x86-64-v3") ? 0 : 1;
}
