# Finds every third-party library with find_package and, when one is missing, stops with the
# name of the Debian package that provides it (tools/setup.sh installs them all).

macro(tensorloom_require name debian_package)
  find_package(${name} ${ARGN} QUIET)
  if(NOT ${name}_FOUND)
    message(FATAL_ERROR
      "tensorloom: ${name} not found. Install the Debian package '${debian_package}' "
      "(or run tools/setup.sh, which installs every dependency).")
  endif()
endmacro()

# Eigen first and in CONFIG mode: CGAL puts its own FindEigen3.cmake on the module path,
# which defines no Eigen3::Eigen target.
tensorloom_require(Eigen3 libeigen3-dev 3.3 NO_MODULE)
tensorloom_require(TBB libtbb-dev)
tensorloom_require(embree libembree-dev 3)
tensorloom_require(OpenEXR libopenexr-dev)
tensorloom_require(Imath libopenexr-dev)
tensorloom_require(OpenImageIO libopenimageio-dev)
tensorloom_require(CGAL libcgal-dev)
tensorloom_require(ZLIB zlib1g-dev)
# PNG previews are written with libpng itself (src/core/png_file.h), not through OpenImageIO.
tensorloom_require(PNG libpng-dev)
tensorloom_require(nlohmann_json nlohmann-json3-dev)
tensorloom_require(CLI11 libcli11-dev)
tensorloom_require(fmt libfmt-dev)
# Cairo (PDF pages, raster pages, text) has no CMake package: pkg-config finds it.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(CAIRO QUIET IMPORTED_TARGET cairo cairo-pdf)
endif()
if(NOT CAIRO_FOUND)
  message(FATAL_ERROR
    "tensorloom: cairo not found. Install the Debian package 'libcairo2-dev' "
    "(or run tools/setup.sh, which installs every dependency).")
endif()
# XDMF's heavy data and Exodus II files. The serial HDF5 by its own pkg-config name: with an
# MPI flavour installed beside it (dolfinx pulls libhdf5-openmpi-dev), plain "hdf5" may be
# that one. Exodus II (libexodusii-dev) ships a static library and a header, no CMake package.
pkg_check_modules(HDF5_SERIAL QUIET IMPORTED_TARGET hdf5-serial)
pkg_check_modules(NETCDF QUIET IMPORTED_TARGET netcdf)
# xxHash (checksums of cache files, the field's digest): its header alone, compiled inline
# (core/hash.cpp), so the command loads no further library.
find_path(XXHASH_INCLUDE_DIR xxhash.h)
find_library(EXODUSII_LIBRARY NAMES exoIIv2c)
find_path(EXODUSII_INCLUDE_DIR exodusII.h)
foreach(_dep HDF5_SERIAL:libhdf5-dev NETCDF:libnetcdf-dev EXODUSII_LIBRARY:libexodusii-dev
             EXODUSII_INCLUDE_DIR:libexodusii-dev XXHASH_INCLUDE_DIR:libxxhash-dev)
  string(REPLACE ":" ";" _pair "${_dep}")
  list(GET _pair 0 _var)
  list(GET _pair 1 _pkg)
  if(NOT ${_var} AND NOT ${_var}_FOUND)
    message(FATAL_ERROR
      "tensorloom: ${_var} not found. Install the Debian package '${_pkg}' "
      "(or run tools/setup.sh, which installs every dependency).")
  endif()
endforeach()
add_library(tensorloom_exodusii INTERFACE)
target_include_directories(tensorloom_exodusii SYSTEM INTERFACE ${EXODUSII_INCLUDE_DIR})
target_link_libraries(tensorloom_exodusii INTERFACE ${EXODUSII_LIBRARY} PkgConfig::NETCDF)

if(TENSORLOOM_BUILD_TESTS)
  tensorloom_require(GTest libgtest-dev)
endif()
if(TENSORLOOM_BUILD_BENCH)
  tensorloom_require(benchmark libbenchmark-dev)
endif()

# Debian's exported OpenImageIO target names /usr/include/opencv4, which exists only with
# libopencv-dev installed; CMake then refuses to generate. Drop directories that do not exist.
if(TARGET OpenImageIO::OpenImageIO)
  get_target_property(_oiio_inc OpenImageIO::OpenImageIO INTERFACE_INCLUDE_DIRECTORIES)
  if(_oiio_inc)
    set(_oiio_kept "")
    foreach(_dir IN LISTS _oiio_inc)
      if(EXISTS "${_dir}" OR _dir MATCHES "^\\$<")
        list(APPEND _oiio_kept "${_dir}")
      endif()
    endforeach()
    set_target_properties(OpenImageIO::OpenImageIO PROPERTIES INTERFACE_INCLUDE_DIRECTORIES
                                                              "${_oiio_kept}")
  endif()
endif()
