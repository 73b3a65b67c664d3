# One library per pipeline stage; each links only what it needs, so that test binaries stay
# small and CGAL's -frounding-math never reaches render code.

add_library(tl_core core/error.cpp core/atomic_file.cpp core/json_reader.cpp core/checked_file.cpp
                    core/file_names.cpp
                    core/interrupt.cpp)
target_include_directories(tl_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tl_core PUBLIC nlohmann_json::nlohmann_json)
tensorloom_target_defaults(tl_core)

add_library(tl_field
  field/eigen2.cpp
  field/mesh_metrics.cpp
  field/scalar.cpp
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
  sources/builtin_field.cpp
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

# Shading: what a surface point looks like — patterns, η levels (Eq. 3–5), colour maps, layer
# blending. Pure math below the renderer: render turns rays into surface points, shading turns
# surface points into colour.
add_library(tl_shading
  shading/surface_derivatives.cpp
  shading/color.cpp
  shading/color_map.cpp
  shading/debug_layer.cpp
  shading/frequency.cpp
  shading/stripe_layer.cpp
  shading/weave_layer.cpp
  shading/knit_layer.cpp
  shading/shear_layer.cpp
  shading/noise_layer.cpp
  shading/scalar_color_layer.cpp
  shading/topology_layer.cpp
  shading/layer.cpp)
target_link_libraries(tl_shading PUBLIC tl_cells)
tensorloom_target_defaults(tl_shading)

# Glyphs: analytic ellipsoids (exact intersection), placement, shading — pure math.
add_library(tl_glyphs glyphs/ellipsoid.cpp glyphs/glyph_placement.cpp glyphs/glyph_style.cpp)
target_link_libraries(tl_glyphs PUBLIC tl_shading)
tensorloom_target_defaults(tl_glyphs)

# Renderer: cameras, ray differentials, sampler, the Embree scene, tiles and film.
add_library(tl_render
  render/camera.cpp
  render/ray_differentials.cpp
  render/sampler.cpp
  render/fp_mode.cpp
  render/embree_scene.cpp
  render/embree_glyphs.cpp
  render/renderer.cpp)
target_link_libraries(tl_render PUBLIC tl_shading tl_glyphs embree PRIVATE TBB::tbb)
tensorloom_target_defaults(tl_render)

# Post-processing on the rendered film: blur and opacity steered by a scalar.
add_library(tl_post post/scalar_blur.cpp post/post_render.cpp)
target_link_libraries(tl_post PUBLIC tl_render PRIVATE TBB::tbb)
tensorloom_target_defaults(tl_post)

# EXR through OpenEXR (per-channel types, streaming tiles); previews through OpenImageIO.
add_library(tl_output output/exr_writer.cpp)
target_link_libraries(tl_output PUBLIC tl_render PRIVATE OpenEXR::OpenEXR Imath::Imath)
tensorloom_target_defaults(tl_output)
add_library(tl_preview output/preview_writer.cpp)
target_link_libraries(tl_preview PUBLIC tl_render PRIVATE OpenImageIO::OpenImageIO)
tensorloom_target_defaults(tl_preview)

# Scene files: JSON → SceneDesc, material presets, camera framing.
add_library(tl_scene scene/scene_file.cpp scene/json_values.cpp scene/layer_json.cpp
                     scene/camera_setup.cpp scene/color_ranges.cpp)
target_link_libraries(tl_scene PUBLIC tl_render tl_post tl_sources tl_segmentation)
target_compile_definitions(tl_scene PRIVATE TL_SOURCE_MATERIALS_DIR="${PROJECT_SOURCE_DIR}/materials")
tensorloom_target_defaults(tl_scene)

add_executable(tensorloom
  app/main.cpp
  app/field_options.cpp
  app/cmd_field.cpp
  app/cmd_info.cpp
  app/cmd_segment.cpp
  app/cmd_render.cpp
  app/pipeline.cpp
  app/segmentation_png.cpp)
target_link_libraries(tensorloom PRIVATE tl_sources tl_segmentation tl_cells tl_scene tl_output tl_preview OpenEXR::OpenEXR CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json
                                         OpenImageIO::OpenImageIO TBB::tbb)
target_compile_definitions(tensorloom PRIVATE TENSORLOOM_VERSION="${PROJECT_VERSION}")
tensorloom_target_defaults(tensorloom)
