# The Python module's dependencies: an interpreter that has numpy (its tests and the module's
# arrays need it), that interpreter's headers, and pybind11 — all Debian packages
# (tools/setup.sh). The module is linked from the same static libraries as the command, so
# they are compiled position-independent; -fno-semantic-interposition keeps the compiler's
# inlining (and so the code, and the bits) what it is without -fPIC.
if(NOT TENSORLOOM_PYTHON)
  return()
endif()

# The first `python3` on PATH may be one without the system's packages (a pyenv shim): take the
# first candidate that imports numpy, unless one is named with -DPython3_EXECUTABLE.
if(NOT Python3_EXECUTABLE)
  find_program(tensorloom_path_python python3)
  foreach(candidate ${tensorloom_path_python} /usr/bin/python3)
    execute_process(COMMAND ${candidate} -c "import numpy" RESULT_VARIABLE has_numpy
                    OUTPUT_QUIET ERROR_QUIET)
    if(has_numpy EQUAL 0)
      set(Python3_EXECUTABLE ${candidate} CACHE FILEPATH "The Python the module is built for")
      break()
    endif()
  endforeach()
endif()
find_package(Python3 COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG)
if(NOT Python3_EXECUTABLE OR NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(FATAL_ERROR "The Python module needs a python3 with numpy, its headers and pybind11 "
                      "(tools/setup.sh installs python3-dev, python3-numpy and pybind11-dev), or "
                      "configure with -DTENSORLOOM_PYTHON=OFF")
endif()
message(STATUS "tensorloom: Python module for ${Python3_EXECUTABLE} (${Python3_VERSION})")
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
add_compile_options(-fno-semantic-interposition)
