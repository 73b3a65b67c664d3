# libFuzzer targets (clang only): configure with the `fuzz` preset, run with tools/fuzz.sh.
# The bodies live in fuzz_targets.h, which tests/fuzz/ replays over tests/data/fuzz/.
foreach(target vtk_legacy vtu pvtu scene cache vtp xdmf pvd exodus)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_include_directories(fuzz_${target} PRIVATE ${PROJECT_SOURCE_DIR}/tools)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
  target_link_libraries(fuzz_${target} PRIVATE tl_sources tl_scene tl_cells tl_segmentation)
endforeach()
