# Benchmark programs: plain executables that print figures (never run by ctest).
add_executable(field_bench field_bench.cpp)
target_link_libraries(field_bench PRIVATE tl_sources)
target_include_directories(field_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
tensorloom_target_defaults(field_bench)

add_executable(segment_bench segment_bench.cpp)
target_link_libraries(segment_bench PRIVATE tl_cells tl_segmentation tl_sources)
tensorloom_target_defaults(segment_bench)

add_executable(render_bench render_bench.cpp)
target_link_libraries(render_bench PRIVATE tl_pipeline TBB::tbb fmt::fmt embree)
target_include_directories(render_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
tensorloom_target_defaults(render_bench)

add_executable(glyph_bench glyph_bench.cpp)
target_link_libraries(glyph_bench PRIVATE tl_pipeline TBB::tbb fmt::fmt)
target_include_directories(glyph_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
tensorloom_target_defaults(glyph_bench)

add_executable(phase_bench phase_bench.cpp)
target_link_libraries(phase_bench PRIVATE tl_phase tl_sources)
target_include_directories(phase_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
tensorloom_target_defaults(phase_bench)

add_executable(seam_bench seam_bench.cpp)
target_link_libraries(seam_bench PRIVATE tl_pipeline fmt::fmt)
target_include_directories(seam_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
tensorloom_target_defaults(seam_bench)

add_executable(encoding_report encoding_report.cpp)
target_link_libraries(encoding_report PRIVATE tl_pipeline fmt::fmt)
target_include_directories(encoding_report PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
tensorloom_target_defaults(encoding_report)

add_executable(cut_bench cut_bench.cpp)
target_link_libraries(cut_bench PRIVATE tl_sources)
target_include_directories(cut_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
tensorloom_target_defaults(cut_bench)

add_executable(stripe_report stripe_report.cpp)
target_link_libraries(stripe_report PRIVATE tl_output fmt::fmt)
target_include_directories(stripe_report PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
tensorloom_target_defaults(stripe_report)

add_executable(embree_isa_report embree_isa_report.cpp)
target_link_libraries(embree_isa_report PRIVATE tl_pipeline fmt::fmt embree)
target_include_directories(embree_isa_report PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
tensorloom_target_defaults(embree_isa_report)
