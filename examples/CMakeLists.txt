# The compiled minimal example (docs/architecture.md: the first file to open); CI builds it and
# runs it as a test, so it cannot drift from the pipeline's headers.
add_executable(minimal minimal.cpp)
target_link_libraries(minimal PRIVATE tl_pipeline_output)
tensorloom_target_defaults(minimal)
