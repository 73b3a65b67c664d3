# The instruction set of the project's own code, fixed when the project is configured.
#
#   -DTENSORLOOM_ISA=auto       (default) x86-64-v3 if the configuring CPU has it, else x86-64
#   -DTENSORLOOM_ISA=x86-64     the x86-64 baseline (SSE2): runs on every x86-64 CPU
#   -DTENSORLOOM_ISA=x86-64-v3  AVX2, FMA, BMI2 (Haswell, 2013, and later; Zen)
#
# Nothing picks an instruction set at run time. Both levels give the same bits: no fused
# multiply-add is ever emitted (-ffp-contract=off for our code, -mno-fma for the libraries'
# headers: FMA rounds differently) and our vector code uses only operations IEEE 754 rounds
# exactly (src/shading/lanes.h), so the wider registers change how fast an image is made, not
# the image (docs/performance.md, Determinism; tools/check_isa_bits.sh checks it). A binary built for x86-64-v3 refuses to start on a CPU without it
# (src/app/isa_guard.cpp) instead of failing on an illegal instruction.
set(TENSORLOOM_ISA "auto" CACHE STRING "x86-64, x86-64-v3 or auto")
set_property(CACHE TENSORLOOM_ISA PROPERTY STRINGS auto x86-64 x86-64-v3)

set(TENSORLOOM_ISA_FLAGS "")
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  set(isa "${TENSORLOOM_ISA}")
  if(isa STREQUAL "auto")
    try_run(tl_isa_run tl_isa_compiled
      SOURCES "${CMAKE_CURRENT_LIST_DIR}/has_x86_64_v3.c"
      RUN_OUTPUT_VARIABLE tl_isa_output)
    if(tl_isa_compiled AND tl_isa_run EQUAL 0)
      set(isa "x86-64-v3")
    else()
      set(isa "x86-64")
    endif()
  endif()
  if(NOT isa MATCHES "^(x86-64|x86-64-v3)$")
    message(FATAL_ERROR "TENSORLOOM_ISA is '${TENSORLOOM_ISA}': use auto, x86-64 or x86-64-v3")
  endif()
  set(TENSORLOOM_ISA_FLAGS -march=${isa} -mtune=generic)
  if(isa STREQUAL "x86-64-v3")
    # No FMA instruction anywhere: -ffp-contract=off keeps the compiler from fusing our a*b+c,
    # but Eigen's and CGAL's headers call FMA intrinsics wherever __FMA__ is defined (Eigen's
    # dense product kernels, a CGAL segment intersection), which round differently from the
    # baseline's multiply-then-add. Without FMA the two sets give the same bits by construction.
    list(APPEND TENSORLOOM_ISA_FLAGS -mno-fma)
  endif()
  set(TENSORLOOM_ISA_EFFECTIVE "${isa}")
  message(STATUS "tensorloom: instruction set ${isa} (TENSORLOOM_ISA=${TENSORLOOM_ISA})")
else()
  set(TENSORLOOM_ISA_EFFECTIVE "none")
  message(STATUS "tensorloom: not x86-64, the compiler's default instruction set")
endif()
# Always: a compiler whose default contracts a*b+c into one FMA would round differently.
add_compile_options(${TENSORLOOM_ISA_FLAGS} -ffp-contract=off)
