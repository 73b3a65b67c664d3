# Benchmark programs: plain executables that print figures (never run by ctest).
add_executable(field_bench field_bench.cpp)
target_link_libraries(field_bench PRIVATE tl_sources)
tensorloom_target_defaults(field_bench)

add_executable(segment_bench segment_bench.cpp)
target_link_libraries(segment_bench PRIVATE tl_cells tl_segmentation tl_sources)
tensorloom_target_defaults(segment_bench)

add_executable(render_bench render_bench.cpp)
target_link_libraries(render_bench PRIVATE tl_render tl_cells tl_segmentation tl_sources TBB::tbb fmt::fmt)
tensorloom_target_defaults(render_bench)

add_executable(glyph_bench glyph_bench.cpp)
target_link_libraries(glyph_bench PRIVATE tl_render TBB::tbb fmt::fmt)
tensorloom_target_defaults(glyph_bench)
