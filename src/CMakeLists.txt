# One library per pipeline stage; each links only what it needs, so that test binaries stay
# small and CGAL's -frounding-math never reaches render code.

add_library(tl_core core/error.cpp core/atomic_file.cpp core/json_reader.cpp core/checked_file.cpp)
target_include_directories(tl_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tl_core PUBLIC nlohmann_json::nlohmann_json)
tensorloom_target_defaults(tl_core)

add_library(tl_field
  field/eigen2.cpp
  field/invariants.cpp
  field/mesh_validation.cpp
  field/point_locator.cpp
  field/field_summary.cpp
  field/mesh_boundary.cpp)
target_link_libraries(tl_field PUBLIC tl_core)
tensorloom_target_defaults(tl_field)

add_library(tl_sources
  sources/boussinesq.cpp
  sources/cube_load.cpp
  sources/plane_cut.cpp
  sources/byte_reader.cpp
  sources/base64.cpp
  sources/xml_lite.cpp
  sources/vtk_dataset.cpp
  sources/vtk_legacy_reader.cpp
  sources/vtu_reader.cpp
  sources/vtu_builder.cpp
  sources/vtu_writer.cpp
  sources/read_field.cpp)
target_link_libraries(tl_sources PUBLIC tl_field PRIVATE Eigen3::Eigen TBB::tbb ZLIB::ZLIB)
tensorloom_target_defaults(tl_sources)


add_library(tl_topology
  topology/degenerate_points.cpp
  topology/tensorline.cpp
  topology/topology_graph.cpp)
target_link_libraries(tl_topology PUBLIC tl_field PRIVATE TBB::tbb)
tensorloom_target_defaults(tl_topology)

# CGAL lives here only, linked PRIVATE so that -frounding-math stays in this library.
add_library(tl_segmentation
  segmentation/planar_map.cpp
  segmentation/segmentation.cpp
  segmentation/params_json.cpp
  segmentation/cache.cpp
  segmentation/export.cpp)
target_link_libraries(tl_segmentation PUBLIC tl_topology PRIVATE tl_sources CGAL::CGAL TBB::tbb)
tensorloom_target_defaults(tl_segmentation)


add_library(tl_cells
  cells/resample.cpp
  cells/triangulate.cpp
  cells/parameterize.cpp
  cells/barycentroid.cpp
  cells/cell_geometry.cpp
  cells/cells_io.cpp)
target_link_libraries(tl_cells PUBLIC tl_segmentation PRIVATE tl_sources CGAL::CGAL Eigen3::Eigen TBB::tbb)
tensorloom_target_defaults(tl_cells)

# The renderer's math so far (cameras, ray differentials, η); Embree, tiles and film follow.
add_library(tl_render render/camera.cpp render/ray_differentials.cpp render/sampler.cpp)
target_link_libraries(tl_render PUBLIC tl_field)
tensorloom_target_defaults(tl_render)

add_executable(tensorloom
  app/main.cpp
  app/field_options.cpp
  app/cmd_field.cpp
  app/cmd_info.cpp
  app/cmd_segment.cpp
  app/segmentation_png.cpp)
target_link_libraries(tensorloom PRIVATE tl_sources tl_segmentation tl_cells CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json
                                         OpenImageIO::OpenImageIO TBB::tbb)
target_compile_definitions(tensorloom PRIVATE TENSORLOOM_VERSION="${PROJECT_VERSION}")
tensorloom_target_defaults(tensorloom)
