# The Python module: `import tensorloom` (docs/python.md). The compiled part `_tensorloom` and
# the package's Python files are put together in ${CMAKE_BINARY_DIR}/tensorloom, so the
# build folder is importable as it is (PYTHONPATH=build, or Python started in build/), and
# `cmake --install` copies the same package into Python's site-packages.
# NO_EXTRAS: no link-time optimisation, so the libraries' code is what the command runs.
pybind11_add_module(_tensorloom MODULE NO_EXTRAS
  module.cpp
  py_errors.cpp
  py_field.cpp
  py_scene.cpp
  py_render.cpp
  py_segment.cpp)
target_link_libraries(_tensorloom PRIVATE tl_pipeline_output tl_pipeline tl_build_info tl_sources
                                          tl_segmentation tl_cells tl_scene tl_output tl_preview
                                          fmt::fmt nlohmann_json::nlohmann_json TBB::tbb)
tensorloom_target_defaults(_tensorloom)
# pybind11's headers are not ours to hold to our warnings.
target_compile_options(_tensorloom PRIVATE -Wno-shadow -Wno-conversion)

set(tensorloom_package ${CMAKE_BINARY_DIR}/tensorloom)
set_target_properties(_tensorloom PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${tensorloom_package})
file(GLOB tensorloom_python_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tensorloom/*.py)
foreach(file ${tensorloom_python_files})
  get_filename_component(name ${file} NAME)
  configure_file(${file} ${tensorloom_package}/${name} COPYONLY)
endforeach()

# Installed where the interpreter it was built for finds packages, as a path under the prefix
# so that --prefix moves it (Debian's scheme names /usr/local/lib/python3.X/dist-packages as
# "local/lib/…" under /usr: the "local/" is the default prefix's, dropped).
execute_process(COMMAND ${Python3_EXECUTABLE} -c
                "import sysconfig; p = sysconfig.get_path('platlib', vars={'platbase': '', 'base': ''}).lstrip('/'); print(p[6:] if p.startswith('local/') else p)"
                OUTPUT_VARIABLE tensorloom_python_site OUTPUT_STRIP_TRAILING_WHITESPACE)
set(TENSORLOOM_PYTHON_INSTALL_DIR ${tensorloom_python_site} CACHE STRING
    "Where cmake --install puts the Python package, under the prefix")
install(TARGETS _tensorloom LIBRARY DESTINATION ${TENSORLOOM_PYTHON_INSTALL_DIR}/tensorloom)
install(FILES ${tensorloom_python_files} DESTINATION ${TENSORLOOM_PYTHON_INSTALL_DIR}/tensorloom)
# The image plugin beside the package too (core/image_files.h looks in the module's folder).
install(TARGETS tensorloom-images LIBRARY DESTINATION ${TENSORLOOM_PYTHON_INSTALL_DIR}/tensorloom)
