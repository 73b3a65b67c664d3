# One library per pipeline stage; each links only what it needs, so that test binaries stay
# small and CGAL's -frounding-math never reaches render code.

add_library(tl_core core/error.cpp core/check.cpp core/hash.cpp core/atomic_file.cpp core/json_reader.cpp core/checked_file.cpp
                    core/file_names.cpp
                    core/interrupt.cpp core/input_file.cpp
                    core/memory_estimate.cpp core/image_files.cpp core/png_file.cpp)
target_include_directories(tl_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(tl_core SYSTEM PRIVATE ${XXHASH_INCLUDE_DIR})
target_link_libraries(tl_core PUBLIC nlohmann_json::nlohmann_json PRIVATE PNG::PNG ${CMAKE_DL_LIBS})
tensorloom_target_defaults(tl_core)

# PNG and TIFF files through OpenImageIO, in a plugin opened when a run first needs one
# (core/image_files.h): the command and the Python module link no OpenImageIO, so
# an EXR-only run does not load its ~200 libraries.
add_library(tensorloom-images MODULE core/image_plugin.cpp)
target_include_directories(tensorloom-images PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(tensorloom-images PRIVATE OpenImageIO::OpenImageIO)
tensorloom_target_defaults(tensorloom-images)
add_dependencies(tl_core tensorloom-images)
# Under the sanitizers the plugin's code is linked in instead (OpenImageIO loaded at start-up, as
# before the plugin): LeakSanitizer's stop-the-world tracer crashed at exit, now and then, in
# processes that had opened it by dlopen (twice, in two ASan suites: a PNG writer each time, at
# the same code address; never in three full CI runs with it linked) — a fault of the sanitizer,
# which would fail CI at random.
if(TENSORLOOM_SANITIZE)
  target_sources(tl_core PRIVATE core/image_plugin.cpp)
  target_link_libraries(tl_core PRIVATE OpenImageIO::OpenImageIO)
  set(tensorloom_plugin_linked ";TENSORLOOM_IMAGE_PLUGIN_LINKED=1")
endif()
include(GNUInstallDirs)
set_source_files_properties(core/image_files.cpp PROPERTIES COMPILE_DEFINITIONS
  "TENSORLOOM_PLUGIN_BUILD_DIR=\"${CMAKE_CURRENT_BINARY_DIR}\";TENSORLOOM_PLUGIN_INSTALL_DIR=\"${CMAKE_INSTALL_FULL_LIBDIR}/tensorloom\"${tensorloom_plugin_linked}")
install(TARGETS tensorloom-images LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/tensorloom)

add_library(tl_field
  field/eigen2.cpp
  field/mesh_metrics.cpp
  field/local_origin.cpp
  field/scalar.cpp
  field/invariants.cpp
  field/mesh_repair.cpp
  field/mesh_validation.cpp
  field/point_locator.cpp
  field/field_summary.cpp
  field/mesh_boundary.cpp
  field/mesh_edges.cpp
  field/field_scale.cpp)
target_link_libraries(tl_field PUBLIC tl_core PRIVATE fmt::fmt TBB::tbb)
tensorloom_target_defaults(tl_field)

add_library(tl_sources
  sources/boussinesq.cpp
  sources/cube_load.cpp
  sources/plane_cut.cpp
  sources/builtin_field.cpp
  sources/cantilever.cpp
  sources/byte_reader.cpp
  sources/base64.cpp
  sources/xml_lite.cpp
  sources/vtk_dataset.cpp
  sources/vtk_cells.cpp
  sources/vtk_legacy_reader.cpp
  sources/vtu_reader.cpp
  sources/pvtu_reader.cpp
  sources/vtu_builder.cpp
  sources/vtu_writer.cpp
  sources/pvd_reader.cpp
  sources/solid_cut.cpp
  sources/time_steps.cpp
  sources/hdf5_data.cpp
  sources/xdmf_reader.cpp
  sources/exodus_reader.cpp
  sources/named_components.cpp
  sources/read_field.cpp
  sources/tensor_components.cpp)
target_link_libraries(tl_sources PUBLIC tl_field PRIVATE Eigen3::Eigen TBB::tbb ZLIB::ZLIB
                                                         PkgConfig::HDF5_SERIAL tensorloom_exodusii)
tensorloom_target_defaults(tl_sources)


add_library(tl_topology
  topology/degenerate_points.cpp
  topology/degenerate_clusters.cpp
  topology/tensorline.cpp
  topology/topology_graph.cpp
  topology/even_tensorlines.cpp)
target_link_libraries(tl_topology PUBLIC tl_field PRIVATE TBB::tbb)
tensorloom_target_defaults(tl_topology)

# The global stripe phase per eigenvector field (Knöppel et al. 2015) on the field's own mesh.
add_library(tl_phase phase/stripe_phase.cpp phase/subdivided_mesh.cpp phase/phase_setup.cpp phase/stripe_phase_io.cpp
                     phase/phase_alignment.cpp)
target_link_libraries(tl_phase PUBLIC tl_topology PRIVATE Eigen3::Eigen TBB::tbb)
tensorloom_target_defaults(tl_phase)

# CGAL lives here only, linked PRIVATE so that -frounding-math stays in this library.
add_library(tl_segmentation
  segmentation/planar_map.cpp
  segmentation/segmentation.cpp
  segmentation/refiner.cpp
  segmentation/uncut_regions.cpp
  segmentation/params_json.cpp
  segmentation/cache.cpp
  segmentation/export.cpp
  segmentation/quality.cpp
  segmentation/trajectories.cpp)
target_link_libraries(tl_segmentation PUBLIC tl_topology PRIVATE tl_sources CGAL::CGAL TBB::tbb fmt::fmt)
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
# One file per layer kind (shading/*_layer.cpp, picked up by name so that a new kind is its own
# file plus its line in shading/layer.h's LayerKind), and what the kinds share.
file(GLOB tl_layer_kinds CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/shading/*_layer.cpp)
add_library(tl_shading
  shading/surface_derivatives.cpp
  shading/color.cpp
  shading/color_map.cpp
  shading/frequency.cpp
  shading/pattern_frame.cpp
  shading/pattern_color.cpp
  shading/layer_params.cpp
  shading/line_art.cpp
  shading/layer.cpp
  shading/shading_batch.cpp
  ${tl_layer_kinds})
target_link_libraries(tl_shading PUBLIC tl_cells tl_core)
tensorloom_target_defaults(tl_shading)

# Glyphs: analytic ellipsoids (exact intersection), placement, shading — pure math.
add_library(tl_glyphs glyphs/ellipsoid.cpp glyphs/ellipsoid_lanes.cpp glyphs/superquadric.cpp
            glyphs/glyph_placement.cpp
            glyphs/glyph_style.cpp glyphs/cross_glyph.cpp)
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
  render/field_records.cpp
  render/renderer.cpp)
target_link_libraries(tl_render PUBLIC tl_shading tl_glyphs tl_phase embree PRIVATE TBB::tbb)
tensorloom_target_defaults(tl_render)

# Post-processing on the rendered film: blur and opacity steered by a scalar.
add_library(tl_post post/scalar_blur.cpp post/post_render.cpp)
target_link_libraries(tl_post PUBLIC tl_render PRIVATE TBB::tbb)
tensorloom_target_defaults(tl_post)

# EXR through OpenEXR (per-channel types, streaming tiles); previews through OpenImageIO.
add_library(tl_output output/exr_writer.cpp output/exr_reader.cpp output/exr_compare.cpp
                      output/flip.cpp)
target_link_libraries(tl_output PUBLIC tl_render PRIVATE OpenEXR::OpenEXR Imath::Imath)
tensorloom_target_defaults(tl_output)
add_library(tl_preview output/preview_writer.cpp output/quantize8.cpp output/segmentation_png.cpp
                       output/difference_png.cpp output/rgb_image.cpp output/exr_preview.cpp)
target_link_libraries(tl_preview PUBLIC tl_render tl_segmentation tl_output)
tensorloom_target_defaults(tl_preview)

# Figures: page layout, colour bars, ticks, and their PDF, SVG and raster pages (Cairo).
add_library(tl_figure figure/ticks.cpp figure/text_metrics.cpp figure/figure_layout.cpp
                      figure/figure_canvas.cpp figure/cairo_figure.cpp figure/svg_figure.cpp
                      figure/annotation_overlay.cpp)
target_link_libraries(tl_figure PUBLIC tl_render tl_shading PRIVATE PkgConfig::CAIRO fmt::fmt)
tensorloom_target_defaults(tl_figure)

# Scene files: JSON → SceneDesc (plain data), material presets.
add_library(tl_scene scene/scene_file.cpp scene/json_values.cpp scene/layer_json.cpp
                     scene/print_size.cpp)
target_link_libraries(tl_scene PUBLIC tl_shading tl_glyphs tl_post tl_sources tl_segmentation tl_cells
                       PRIVATE fmt::fmt)
target_compile_definitions(tl_scene PRIVATE TL_SOURCE_MATERIALS_DIR="${PROJECT_SOURCE_DIR}/materials")
tensorloom_target_defaults(tl_scene)

# The pipeline stage: a scene description to a prepared scene (field, cached segmentation and
# cells, ranges, glyphs, overlays, Embree scene, camera) — and, in a library of its own so that
# test binaries that render to memory do not load OpenImageIO, on to the output files.
add_library(tl_pipeline pipeline/stage_cache.cpp pipeline/cache_folder.cpp pipeline/camera_setup.cpp
                        pipeline/color_ranges.cpp pipeline/prepared_scene.cpp)
target_link_libraries(tl_pipeline PUBLIC tl_scene tl_render tl_post tl_cells tl_segmentation
                                         tl_sources PRIVATE fmt::fmt TBB::tbb)
tensorloom_target_defaults(tl_pipeline)
add_library(tl_pipeline_output pipeline/write_outputs.cpp pipeline/figure_outputs.cpp
                               pipeline/farm.cpp pipeline/test_suite.cpp pipeline/suite_report.cpp
                               pipeline/provenance.cpp)
target_link_libraries(tl_pipeline_output PUBLIC tl_pipeline tl_output tl_preview tl_figure
                                         PRIVATE fmt::fmt nlohmann_json::nlohmann_json)
tensorloom_target_defaults(tl_pipeline_output)

# The source revision every render records (pipeline/provenance.h), read when CMake configures
# and again whenever a commit or a checkout moves HEAD (.git/logs/HEAD); "unknown" outside git.
set(TENSORLOOM_REVISION "unknown")
find_package(Git QUIET)
if(GIT_FOUND AND IS_DIRECTORY "${PROJECT_SOURCE_DIR}/.git")
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --short=12 HEAD
                  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} OUTPUT_VARIABLE git_revision
                  OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE git_status)
  if(git_status EQUAL 0 AND git_revision)
    set(TENSORLOOM_REVISION "${git_revision}")
  endif()
  if(EXISTS "${PROJECT_SOURCE_DIR}/.git/logs/HEAD")
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/.git/logs/HEAD")
  endif()
endif()
# This build as every render records it, for the command and the Python module: its own small
# library, so that a new revision recompiles one file.
add_library(tl_build_info pipeline/build_info.cpp)
target_link_libraries(tl_build_info PUBLIC tl_core)
target_compile_definitions(tl_build_info PRIVATE TENSORLOOM_VERSION="${PROJECT_VERSION}"
                           TENSORLOOM_ISA_NAME="${TENSORLOOM_ISA_EFFECTIVE}"
                           TENSORLOOM_REVISION="${TENSORLOOM_REVISION}")
tensorloom_target_defaults(tl_build_info)

add_executable(tensorloom
  app/main.cpp
  app/isa_guard.cpp
  app/huge_page_new.cpp
  app/field_options.cpp
  app/cmd_field.cpp
  app/cmd_info.cpp
  app/cmd_segment.cpp
  app/cmd_render.cpp
  app/cmd_farm.cpp
  app/cmd_cache.cpp
  app/cmd_compare.cpp
  app/cmd_test.cpp
  app/scene_overrides.cpp)
target_link_libraries(tensorloom PRIVATE tl_pipeline_output tl_build_info tl_pipeline tl_sources tl_segmentation tl_cells tl_scene tl_output tl_preview OpenEXR::OpenEXR CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json
                                         TBB::tbb)
target_compile_definitions(tensorloom PRIVATE TENSORLOOM_VERSION="${PROJECT_VERSION}"
                                              TENSORLOOM_ISA_NAME="${TENSORLOOM_ISA_EFFECTIVE}")
# The guard must itself run on any x86-64 CPU (the last -march wins).
if(TENSORLOOM_ISA_EFFECTIVE STREQUAL "x86-64-v3")
  set_source_files_properties(app/isa_guard.cpp PROPERTIES COMPILE_OPTIONS "-march=x86-64"
                              COMPILE_DEFINITIONS TENSORLOOM_ISA_V3=1)
endif()
tensorloom_target_defaults(tensorloom)

install(TARGETS tensorloom RUNTIME DESTINATION bin)

# The Python module (docs/python.md): the same libraries behind `import tensorloom`.
if(TENSORLOOM_PYTHON)
  add_subdirectory(python)
endif()
