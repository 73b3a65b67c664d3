include(GoogleTest)

# One test binary per stage keeps link times short and failures easy to place.
function(tensorloom_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE TL_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
  tensorloom_target_defaults(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()
