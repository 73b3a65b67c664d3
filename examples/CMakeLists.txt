# The compiled minimal example (docs/architecture.md: the first file to open); CI builds it and
# runs it as a test, so it cannot drift from the pipeline's headers.
add_executable(minimal minimal.cpp)
target_link_libraries(minimal PRIVATE tl_pipeline_output)
tensorloom_target_defaults(minimal)

# The Python example (docs/python.md's worked example, verbatim): CI runs it as written.
if(TENSORLOOM_PYTHON)
  add_test(NAME example.python_figure
           COMMAND sh -c "rm -rf python_figure && mkdir python_figure && ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python_figure.py python_figure && test -s python_figure/kirsch.png && test -s python_figure/kirsch.pdf && echo example-ok")
  set_tests_properties(example.python_figure PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR};TENSORLOOM_CACHE=${CMAKE_CURRENT_BINARY_DIR}/cache_python_figure"
    PASS_REGULAR_EXPRESSION "example-ok")
endif()
