cmake_minimum_required(VERSION 3.25)
project(tensorloom VERSION 0.1.0 LANGUAGES CXX C)

# Release unless told otherwise: the renderer is numeric code that is useless at -O0.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(TENSORLOOM_WERROR "Treat warnings in project code as errors" ON)
option(TENSORLOOM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(TENSORLOOM_BUILD_TESTS "Build the GoogleTest suite" ON)
option(TENSORLOOM_BUILD_BENCH "Build the benchmark programs in tools/bench" ON)
option(TENSORLOOM_FUZZ "Build the libFuzzer targets in tools/fuzz (clang; see tools/fuzz.sh)" OFF)
# The Python module (docs/python.md). Not under the sanitizers: Python itself is not built with
# them, so an ASan module cannot be loaded into it.
option(TENSORLOOM_PYTHON "Build the Python module (pybind11, Python's headers, numpy)" ON)
if(TENSORLOOM_SANITIZE OR TENSORLOOM_FUZZ)
  set(TENSORLOOM_PYTHON OFF)
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(TensorloomDependencies)
include(TensorloomWarnings)
include(TensorloomIsa)
include(TensorloomPython)

enable_testing()
add_subdirectory(src)
add_subdirectory(examples)
if(TENSORLOOM_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(TENSORLOOM_BUILD_BENCH)
  add_subdirectory(tools/bench)
endif()
if(TENSORLOOM_FUZZ)
  add_subdirectory(tools/fuzz)
endif()
