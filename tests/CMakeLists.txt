include(GoogleTest)

# The include rule of docs/architecture.md: no stage includes a stage above it, every folder of
# src/ has a level, and the document's picture is the table the check enforces.
add_test(NAME architecture.include_layers
         COMMAND python3 ${PROJECT_SOURCE_DIR}/tools/check_layers.py ${PROJECT_SOURCE_DIR}/src
                 --doc ${PROJECT_SOURCE_DIR}/docs/architecture.md)
set_tests_properties(architecture.include_layers PROPERTIES PASS_REGULAR_EXPRESSION "check_layers: 0 upward")
# One function per step: no function in src/ over 100 lines (docs/architecture.md).
add_test(NAME architecture.function_length
         COMMAND python3 ${PROJECT_SOURCE_DIR}/tools/check_function_length.py ${PROJECT_SOURCE_DIR}/src)
set_tests_properties(architecture.function_length PROPERTIES PASS_REGULAR_EXPRESSION "check_function_length: 0 functions over 100 lines")

# One test binary per stage keeps link times short and failures easy to place.
function(tensorloom_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE TL_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  # Failed expectations on the project's structs print values (common/printers.h), not bytes.
  target_compile_options(${name} PRIVATE -include ${CMAKE_CURRENT_SOURCE_DIR}/common/printers.h)
  tensorloom_target_defaults(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

# examples/minimal.cpp, built with the project, renders its EXR, which carries the field's
# scale and one layer of colour (exrheader, from the openexr package).
add_test(NAME example.minimal
         COMMAND sh -c "rm -f example_minimal.exr && $<TARGET_FILE:minimal> example_minimal.exr && exrheader example_minimal.exr")
set_tests_properties(example.minimal PROPERTIES PASS_REGULAR_EXPRESSION "cells, 256x[0-9]+ pixels.*tensorloom:lambdaRef")

tensorloom_test(test_core core/test_core.cpp)
target_link_libraries(test_core PRIVATE tl_core tl_field)

tensorloom_test(test_field
  field/test_eigen2.cpp
  field/test_point_locator.cpp
  field/test_mesh_validation.cpp
  field/test_mesh_repair.cpp
  field/test_mesh_boundary.cpp
  field/test_local_origin.cpp
  field/test_field_scale.cpp
  field/test_scalar.cpp)
target_link_libraries(test_field PRIVATE tl_sources Eigen3::Eigen)

tensorloom_test(test_sources
  sources/test_boussinesq.cpp
  sources/test_vtk_readers.cpp
  sources/test_tensor_components.cpp
  sources/test_vtk_cells.cpp
  sources/test_pvtu.cpp
  sources/test_fem_fixtures.cpp
  sources/test_writer_fixtures.cpp
  sources/test_collections.cpp
  sources/test_solid_cut.cpp
  sources/test_vtu_roundtrip.cpp
  sources/test_malformed_inputs.cpp)
target_link_libraries(test_sources PRIVATE tl_sources nlohmann_json::nlohmann_json)

# The command line: a field is written and read back; a bad file is a one-line error, exit 2.
add_test(NAME cli.field_then_info
         COMMAND sh -c "$<TARGET_FILE:tensorloom> field --load two-point --plane z=0.5 --resolution 33 -q -o cli_field.vtu && $<TARGET_FILE:tensorloom> info --json cli_field.vtu")
# (The JSON is printed only when `field` succeeded, so the pass expression covers both steps.)
set_tests_properties(cli.field_then_info PROPERTIES PASS_REGULAR_EXPRESSION "\"vertices\": 1089")
# Cell-data tensors (TENSORS under CELL_DATA) are found without --array and averaged to the
# points; info says so.
add_test(NAME cli.info_cell_data
         COMMAND $<TARGET_FILE:tensorloom> info ${CMAKE_CURRENT_SOURCE_DIR}/data/vtk/cell_tensors.vtk)
set_tests_properties(cli.info_cell_data PROPERTIES PASS_REGULAR_EXPRESSION "note       tensors from the cell array 'stress', fitted at the points")
# --components: a swapped order is read as named (and said); a layout without xy is refused
# with exit status 2 and a message naming the fix.
add_test(NAME cli.info_components
         COMMAND $<TARGET_FILE:tensorloom> info ${CMAKE_CURRENT_SOURCE_DIR}/data/fem/plate_hole.vtk --array stress --components yy,xx,xy)
set_tests_properties(cli.info_components PROPERTIES PASS_REGULAR_EXPRESSION "note       components of 'stress': yy,xx,xy \\(in the plane\\)")
add_test(NAME cli.info_components_bad
         COMMAND sh -c "$<TARGET_FILE:tensorloom> info ${CMAKE_CURRENT_SOURCE_DIR}/data/fem/plate_hole.vtk --array stress --components xx,yy 2>&1; test $? -eq 2 && echo exit-status-2")
set_tests_properties(cli.info_components_bad PROPERTIES PASS_REGULAR_EXPRESSION "lacks xx, yy or xy.*exit-status-2")
# info prints the scale render draws the field at (λ_ref, A; automatic and given) and its τ_R
# range with that A: a FEM fixture with cell data, so the field is not the built-in one.
add_test(NAME cli.info_render_same_scale
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/info_render_scale.sh $<TARGET_FILE:tensorloom>
                 ${PROJECT_SOURCE_DIR}/scenes ${CMAKE_CURRENT_SOURCE_DIR}/data/fem/lame_cylinder.vtk
                 cache_cli_info_render_scale)
set_tests_properties(cli.info_render_same_scale PROPERTIES PASS_REGULAR_EXPRESSION "info-render-same-scale")
# The same field in other units: the same image, the stress channels scaled (issue 31).
# Issue 30: each real writer's file (tests/data/writers/) renders with nothing but its name,
# and the EXR's lambda1, lambda2 agree with its closed form within 1 % inside the domain.
add_test(NAME cli.writer_fixtures_exr
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/writer_fixtures_exr.py
                 $<TARGET_FILE:tensorloom> ${CMAKE_CURRENT_SOURCE_DIR}/data/writers)
set_tests_properties(cli.writer_fixtures_exr PROPERTIES PASS_REGULAR_EXPRESSION "writer-fixtures-exr")
# `info` on each format says what it read: the steps, the arrays joined, the repairs.
add_test(NAME cli.info_writer_files
         COMMAND sh -c "for f in dolfinx_p1.pvd meshio_lame.exo vtk_cut_slice.vtp; do $<TARGET_FILE:tensorloom> info ${CMAKE_CURRENT_SOURCE_DIR}/data/writers/$f || exit 1; done")
set_tests_properties(cli.info_writer_files PROPERTIES PASS_REGULAR_EXPRESSION "read t = 1 .*joined from the point arrays stress_xx.*721 coincident points welded.*98 triangles with a zero-length side removed")
# A tetrahedral solid cut by a scene's field.cut renders (issue 32's first part).
add_test(NAME cli.render_solid_cut
         COMMAND sh -c "$<TARGET_FILE:tensorloom> render ${PROJECT_SOURCE_DIR}/scenes/default.json --size 64x64 --spp 1 --no-cache -q -o solid_cut.png --set 'field={\"file\": \"${CMAKE_CURRENT_SOURCE_DIR}/data/writers/vtk_cut_solid.vtu\", \"cut\": {\"origin\": [1, 0.5, 0.5], \"normal\": [1, 2, 3]}}' && test -s solid_cut.png && echo solid-cut-rendered")
set_tests_properties(cli.render_solid_cut PROPERTIES PASS_REGULAR_EXPRESSION "solid-cut-rendered")
# Options that would be ignored are refused: a built-in field's with a field file, a file's
# read options without one.
add_test(NAME cli.ignored_field_options_refused
         COMMAND sh -c "$<TARGET_FILE:tensorloom> field ${CMAKE_CURRENT_SOURCE_DIR}/data/writers/vtk_cut_solid.vtu --plane z=0.3 -o never.vtu 2>&1; echo exit-status-$?; $<TARGET_FILE:tensorloom> segment --resolution 17 --no-cache --cut origin=0,0,0,normal=0,0,1 2>&1; echo exit-status-$?; test ! -e never.vtu && echo none-written")
set_tests_properties(cli.ignored_field_options_refused PROPERTIES PASS_REGULAR_EXPRESSION "--plane: a built-in field's option.*exit-status-2.*--cut: reads a field file.*exit-status-2.*none-written")
add_test(NAME cli.solid_cut_commands
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/solid_cut_commands.sh $<TARGET_FILE:tensorloom>
                 ${CMAKE_CURRENT_SOURCE_DIR}/data/writers ${PROJECT_SOURCE_DIR}/scenes/fem-solid-cut.json)
set_tests_properties(cli.solid_cut_commands PROPERTIES PASS_REGULAR_EXPRESSION "solid-cut-commands")
add_test(NAME cli.units_same_image
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/units_same_image.sh $<TARGET_FILE:tensorloom>
                 ${PROJECT_SOURCE_DIR}/scenes)
set_tests_properties(cli.units_same_image PROPERTIES PASS_REGULAR_EXPRESSION "units-same-image")
add_test(NAME cli.bad_file_fails
         COMMAND sh -c "$<TARGET_FILE:tensorloom> info ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt; test $? -eq 2")
# (No pass expression here: the exit status of the `test` decides.)
add_test(NAME cli.bad_file_message
         COMMAND $<TARGET_FILE:tensorloom> info ${CMAKE_CURRENT_SOURCE_DIR}/CMakeLists.txt)
set_tests_properties(cli.bad_file_message PROPERTIES PASS_REGULAR_EXPRESSION "tensorloom: error: .*CMakeLists.txt:byte 0: not a format tensorloom reads")
add_test(NAME cli.bad_parameter_fails
         COMMAND sh -c "$<TARGET_FILE:tensorloom> field --plane z=3 -o never.vtu 2>&1; test $? -eq 2 && test ! -e never.vtu")

tensorloom_test(test_topology
  topology/test_degenerate_points.cpp
  topology/test_tensorline.cpp
  topology/test_even_tensorlines.cpp)
target_link_libraries(test_topology PRIVATE tl_topology)

tensorloom_test(test_phase phase/test_stripe_phase.cpp phase/test_subdivided_mesh.cpp)
target_link_libraries(test_phase PRIVATE tl_phase tl_sources)

tensorloom_test(test_segmentation segmentation/test_segmentation.cpp
  segmentation/test_segmentation_quality.cpp segmentation/test_uncut_regions.cpp
  segmentation/test_segmentation_scale.cpp segmentation/test_segmentation_mirror.cpp
  segmentation/test_trajectories.cpp)
target_link_libraries(test_segmentation PRIVATE tl_segmentation tl_sources TBB::tbb)
# Regression counts of the built-in fields at 97² (update deliberately, with docs/segmentation.md).
target_compile_definitions(test_segmentation PRIVATE
  TL_EXPECT_TWO_POINT_Z_CELLS=234 TL_EXPECT_TWO_POINT_Z_QUADS=173 TL_EXPECT_TWO_POINT_Y_CELLS=76 TL_EXPECT_ONE_POINT_CELLS=132)

tensorloom_test(test_cells cells/test_cells.cpp cells/test_cache_round_trip.cpp)
target_link_libraries(test_cells PRIVATE tl_cells tl_sources)

# segment: report with cells and barycentroids; a wrong config key is a one-line error naming it.
# The report's counts against the .vtu read back (tests/cli/check_segment_report.py).
add_test(NAME cli.segment_report
         COMMAND sh -c "$<TARGET_FILE:tensorloom> segment --resolution 33 --no-cache -q --json cli_seg.json --cells cli_cells.vtu --vtk cli_seg.vtu && test -s cli_seg.vtu && python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_segment_report.py cli_seg.json cli_cells.vtu")
set_tests_properties(cli.segment_report PROPERTIES PASS_REGULAR_EXPRESSION "segment-report-consistent")
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/bad_seg.json "{\"refine\": {\"acuracy\": 0.2}}")
add_test(NAME cli.segment_bad_config
         COMMAND sh -c "$<TARGET_FILE:tensorloom> segment --resolution 17 --no-cache --config ${CMAKE_CURRENT_BINARY_DIR}/bad_seg.json 2>&1; test $? -eq 2 && echo exit-status-2")
# (A pass expression replaces the exit-status check, so the status is echoed and matched too.)
set_tests_properties(cli.segment_bad_config PROPERTIES PASS_REGULAR_EXPRESSION "bad_seg.json:refine.acuracy: unknown key. Fix: did you mean \"accuracy\".*exit-status-2")
# segment --trajectories: both fields' lines as .csv (each line's points one field, spaced as
# asked: tests/cli/check_trajectories_csv.py); a wrong ending is refused before the work, nothing
# written.
add_test(NAME cli.segment_trajectories
         COMMAND sh -c "rm -f traj.csv traj.txt; $<TARGET_FILE:tensorloom> segment --load cantilever --resolution 129 --no-cache -q --trajectories traj.csv --trajectory-separation 0.05 && python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/check_trajectories_csv.py traj.csv 0.05 && $<TARGET_FILE:tensorloom> segment --resolution 17 --no-cache -q --trajectories traj.txt 2>&1; echo exit-status-$?; test ! -e traj.txt && echo none-written")
set_tests_properties(cli.segment_trajectories PROPERTIES PASS_REGULAR_EXPRESSION "trajectories-csv-consistent.*traj.txt: trajectories are written as .vtp or .csv.*exit-status-2.*none-written")
# The build's instruction set (cmake/TensorloomIsa.cmake) is named by --version.
add_test(NAME cli.version_names_the_instruction_set COMMAND tensorloom --version)
set_tests_properties(cli.version_names_the_instruction_set PROPERTIES
                     PASS_REGULAR_EXPRESSION "^tensorloom [0-9.]+ \\(instruction set ${TENSORLOOM_ISA_EFFECTIVE}\\)")
add_test(NAME cli.segment_cache_reuse
         COMMAND sh -c "rm -rf cache_cli_segment_cache_reuse && $<TARGET_FILE:tensorloom> segment --resolution 33 --cache-dir cache_cli_segment_cache_reuse -q && $<TARGET_FILE:tensorloom> segment --resolution 33 --cache-dir cache_cli_segment_cache_reuse && echo both-runs-ok")
set_tests_properties(cli.segment_cache_reuse PROPERTIES PASS_REGULAR_EXPRESSION "from cache.*both-runs-ok")

tensorloom_test(test_render
  render/test_ray_differentials.cpp
  render/test_sampler.cpp
  render/test_renderer.cpp
  render/test_stripes.cpp
  render/test_camera_matrices.cpp
  render/test_field_records.cpp)
target_link_libraries(test_render PRIVATE tl_pipeline TBB::tbb)
target_compile_definitions(test_render PRIVATE TL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# tools/bench/common/stripe_measures.h: the measures the figures are judged by.
target_include_directories(test_render PRIVATE ${PROJECT_SOURCE_DIR}/tools/bench)

tensorloom_test(test_shading shading/test_patterns.cpp shading/test_glyphs.cpp shading/test_post.cpp
                             shading/test_line_art.cpp
                             shading/test_shading_batch.cpp shading/test_parameter_tables.cpp)
target_link_libraries(test_shading PRIVATE tl_pipeline)
target_compile_definitions(test_shading PRIVATE TL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

tensorloom_test(test_scene scene/test_scene_file.cpp scene/test_print_size.cpp
  pipeline/test_side_by_side.cpp pipeline/test_phases_beside_segmentation.cpp)
target_link_libraries(test_scene PRIVATE tl_pipeline)
target_compile_definitions(test_scene PRIVATE TL_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Output files read back with OpenImageIO (the one test binary that links it).
tensorloom_test(test_figure figure/test_figure.cpp)
target_link_libraries(test_figure PRIVATE tl_pipeline_output fmt::fmt)

tensorloom_test(test_output output/test_output.cpp output/test_png_file.cpp output/test_quantize8.cpp pipeline/test_test_suite.cpp
                            pipeline/test_provenance.cpp output/test_flip.cpp
                            pipeline/test_trajectory_channel.cpp)
target_link_libraries(test_output PRIVATE tl_pipeline tl_pipeline_output tl_output tl_preview
                                          OpenImageIO::OpenImageIO Imath::Imath)

# render: the default scene, small, to EXR and PNG; exrheader shows the data channels at their
# types. A bad key is a one-line error naming it, exit 2, and leaves no output behind.
add_test(NAME cli.render_default
         COMMAND sh -c "rm -f cli_render.exr cli_render.png && $<TARGET_FILE:tensorloom> render ${PROJECT_SOURCE_DIR}/scenes/default.json --size 64x48 --spp 1 --cache-dir cache_cli_render_default -q -o cli_render.exr -o cli_render.png && test -s cli_render.png && exrheader cli_render.exr")
set_tests_properties(cli.render_default PROPERTIES PASS_REGULAR_EXPRESSION "R, 16-bit floating-point.*cell.id, 32-bit unsigned integer.*tauR, 32-bit floating-point.*dataWindow \\(type box2i\\): \\(0 0\\) - \\(63 47\\)")
# A stress unit named in the scene appears with the scale in the summary and in the EXR header.
add_test(NAME cli.render_unit
         COMMAND sh -c "rm -f cli_unit.exr && $<TARGET_FILE:tensorloom> render ${PROJECT_SOURCE_DIR}/scenes/default.json --size 32x24 --spp 1 --cache-dir cache_cli_render_default --set 'field.unit=\"MPa\"' -o cli_unit.exr && exrheader cli_unit.exr")
set_tests_properties(cli.render_unit PROPERTIES PASS_REGULAR_EXPRESSION "lambda_ref [0-9.]+ MPa .*tensorloom:stressUnit \\(type string\\): \"MPa\"")
# A paper size with the pixels gives the dpi (64 px on 50.8 mm = 2 in: 32 dpi): in the PNG's pHYs
# (whole pixels per metre, the nearest: 1260, 32.004 dpi), the TIFF's resolution and the EXR's
# xDensity.
add_test(NAME cli.render_print_resolution
         COMMAND sh -c "rm -f print.png print.tif print.exr && $<TARGET_FILE:tensorloom> render ${PROJECT_SOURCE_DIR}/scenes/default.json --size 64x0 --spp 1 --cache-dir cache_cli_render_default --set 'film.size_mm=[50.8,0]' -q -o print.png -o print.tif -o print.exr && iinfo -v print.png && iinfo -v print.tif && exrheader print.exr")
set_tests_properties(cli.render_print_resolution PROPERTIES PASS_REGULAR_EXPRESSION "ResolutionUnit: \"inch\".*XResolution: 32.004\n.*YResolution: 32.004\n.*XResolution: 32\n.*YResolution: 32\n.*sizeMm \\(type v2f\\): \\(50.8 [0-9.]+\\).*xDensity \\(type float\\): 32\n")
# Figures (PDF, SVG, annotated PNG) read back with pdfinfo, pdffonts, pdftotext, pdfimages,
# an XML parse and rsvg-convert (tests/cli/figure_outputs.sh says what each checks).
add_test(NAME cli.figure_outputs
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/figure_outputs.sh $<TARGET_FILE:tensorloom> ${PROJECT_SOURCE_DIR}/scenes cache_cli_figure_outputs)
set_tests_properties(cli.figure_outputs PROPERTIES PASS_REGULAR_EXPRESSION "figure-outputs-ok")
# A farm's crops, rendered by its local script and assembled, equal the single render byte for
# byte (tests/cli/farm_local.sh); tools/farm-test.sh runs the same on a local Slurm.
# Issue 35 (first part): `tensorloom compare` exits 0 same, 1 different, 2 cannot compare.
# The trajectories layer as vector paths in PDF / SVG and as raster lines in the render, the
# same lines within a pixel (tests/cli/trajectories_figure.sh; numpy from the Python CMake found,
# else Debian's, which tools/setup.sh gives numpy).
if(Python3_EXECUTABLE)
  set(TENSORLOOM_TEST_PYTHON ${Python3_EXECUTABLE})
else()
  set(TENSORLOOM_TEST_PYTHON /usr/bin/python3)
endif()
add_test(NAME cli.trajectories_figure
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/trajectories_figure.sh $<TARGET_FILE:tensorloom> ${TENSORLOOM_TEST_PYTHON})
set_tests_properties(cli.trajectories_figure PROPERTIES PASS_REGULAR_EXPRESSION "line-art-within-a-pixel.*line-art-within-a-pixel")
add_test(NAME cli.compare_command
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/compare_command.sh $<TARGET_FILE:tensorloom>
                 ${PROJECT_SOURCE_DIR}/scenes)
set_tests_properties(cli.compare_command PROPERTIES PASS_REGULAR_EXPRESSION "compare-command-ok")
# Issue 33: Fig. 1 as the paper draws it, measured on the render (a 4:1 ellipse in its circle).
add_test(NAME cli.fig1_ellipse
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/fig1_ellipse.sh $<TARGET_FILE:tensorloom>
                 ${PROJECT_SOURCE_DIR}/scenes)
set_tests_properties(cli.fig1_ellipse PROPERTIES PASS_REGULAR_EXPRESSION "fig1-ellipse-ok")
# Issue 33: the cache's size limit (least recently used files go) and `tensorloom cache`.
add_test(NAME cli.cache_command
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/cache_command.sh $<TARGET_FILE:tensorloom>
                 ${PROJECT_SOURCE_DIR}/scenes)
set_tests_properties(cli.cache_command PROPERTIES PASS_REGULAR_EXPRESSION "cache-command-ok")
# Issue 33: a phase period raised by film.phase_memory_mb is said, with the budget it needs.
add_test(NAME cli.phase_budget
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/phase_budget.sh $<TARGET_FILE:tensorloom>
                 ${PROJECT_SOURCE_DIR}/scenes)
set_tests_properties(cli.phase_budget PROPERTIES PASS_REGULAR_EXPRESSION "phase-budget-ok")
# Issue 34, item 3: a mesh at 10^6 and 10^9 renders the EXR it renders at the origin.
add_test(NAME cli.far_from_origin
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/far_from_origin.sh $<TARGET_FILE:tensorloom>)
set_tests_properties(cli.far_from_origin PROPERTIES PASS_REGULAR_EXPRESSION
                     "far-from-origin-same-image")
# Issue 34: odd inputs, interrupts and farms as a hostile but realistic user meets them: exits,
# messages, files left behind, bounds on time and memory (tests/cli/reliability.py).
add_test(NAME cli.reliability
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/reliability.py $<TARGET_FILE:tensorloom>
                 ${PROJECT_SOURCE_DIR}/scenes)
set_tests_properties(cli.reliability PROPERTIES PASS_REGULAR_EXPRESSION "reliability-ok"
                     TIMEOUT 1500)
add_test(NAME cli.farm_local
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/farm_local.sh $<TARGET_FILE:tensorloom> ${PROJECT_SOURCE_DIR}/scenes)
set_tests_properties(cli.farm_local PROPERTIES PASS_REGULAR_EXPRESSION "farm-local-ok")
# Annotations burnt into the EXR's colour in their corner only; data channels unchanged.
add_test(NAME cli.annotations_in_exr
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/annotations_in_exr.sh $<TARGET_FILE:tensorloom> ${PROJECT_SOURCE_DIR}/scenes cache_cli_annotations_in_exr)
set_tests_properties(cli.annotations_in_exr PROPERTIES PASS_REGULAR_EXPRESSION "annotations-in-exr-ok")
# A preview alone is rendered without the data ray (colour only): its bytes equal those of the
# preview written beside an EXR, whose data channels are there (cell.id in the header).
add_test(NAME cli.preview_alone_equals_preview_beside_exr
         COMMAND sh -c "rm -f alone.png both.png both.exr && $<TARGET_FILE:tensorloom> render ${PROJECT_SOURCE_DIR}/scenes/default.json --size 48x48 --spp 3 --cache-dir cache_cli_render_default -q -o alone.png && $<TARGET_FILE:tensorloom> render ${PROJECT_SOURCE_DIR}/scenes/default.json --size 48x48 --spp 3 --cache-dir cache_cli_render_default -q -o both.png -o both.exr && cmp alone.png both.png && exrheader both.exr | grep -c 'cell.id' && echo same-preview")
set_tests_properties(cli.preview_alone_equals_preview_beside_exr PROPERTIES PASS_REGULAR_EXPRESSION "1\nsame-preview")
add_test(NAME cli.render_bad_key
         COMMAND sh -c "$<TARGET_FILE:tensorloom> render ${PROJECT_SOURCE_DIR}/scenes/default.json --set film.spp=-4 -o never.exr 2>&1; test $? -eq 2 && test ! -e never.exr && echo exit-status-2")
set_tests_properties(cli.render_bad_key PROPERTIES PASS_REGULAR_EXPRESSION "default.json:film.spp: expected a positive integer.*got -4.*exit-status-2")
add_test(NAME cli.render_bad_crop_leaves_nothing
         COMMAND sh -c "$<TARGET_FILE:tensorloom> render ${PROJECT_SOURCE_DIR}/scenes/default.json --size 32x32 --crop 0,0,40,8 --cache-dir cache_cli_render_bad_crop_leaves_nothing -o never.exr 2>&1; test $? -eq 2 && test ! -e never.exr && ! ls never* .never* 2>/dev/null && echo exit-status-2")
set_tests_properties(cli.render_bad_crop_leaves_nothing PROPERTIES PASS_REGULAR_EXPRESSION "film.crop: the crop .*exit-status-2")
# Two crops, rendered apart (two threads) and summed with oiiotool, are the full render (one
# thread, which also solved the global phase the crops read from the cache) bit for bit.
add_test(NAME cli.render_crops_assemble
         COMMAND sh -c "R='$<TARGET_FILE:tensorloom> render ${PROJECT_SOURCE_DIR}/scenes/default.json --size 64x48 --spp 2 --cache-dir cache_cli_render_crops_assemble -q' && $R --threads 1 -o crop_full.exr && $R --threads 2 --crop 0,0,64,21 -o crop_top.exr && $R --threads 2 --crop 0,21,64,48 -o crop_bottom.exr && oiiotool crop_top.exr crop_bottom.exr --add -d float -d R=half -d G=half -d B=half -d A=half -d cell.id=uint -o crop_sum.exr && idiff -fail 0 -warn 0 crop_full.exr crop_sum.exr")
set_tests_properties(cli.render_crops_assemble PROPERTIES PASS_REGULAR_EXPRESSION "PASS")

# The one-point load's cell geometry (cells whose loops visit a point twice) is read back from
# the cache on the second render, with no warning (issue 17).
add_test(NAME cli.render_one_point_cache_reused
         COMMAND sh -c "rm -rf cache_one_point && R='$<TARGET_FILE:tensorloom> render ${PROJECT_SOURCE_DIR}/scenes/fig5a-glyphs.json --size 48x48 --spp 1 --cache-dir cache_one_point -o one_point.png' && $R -q && $R 2>&1 && echo second-run-ok")
set_tests_properties(cli.render_one_point_cache_reused PROPERTIES
                     PASS_REGULAR_EXPRESSION "\\(from cache\\).*second-run-ok" FAIL_REGULAR_EXPRESSION "warning")

# Every scene in scenes/ renders (128², 1 spp) to a 128 × 128 image that is not constant.
add_test(NAME cli.render_every_scene
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/render_every_scene.sh $<TARGET_FILE:tensorloom> ${PROJECT_SOURCE_DIR}/scenes cache_cli_render_every_scene)
set_tests_properties(cli.render_every_scene PROPERTIES PASS_REGULAR_EXPRESSION "all-scenes-rendered")
# The project's regression renders as a user's suite (tests/suite/suite.json, docs/testing.md):
# every scene against its reference EXR, colour at Blender's tolerance, data channels exact.
add_test(NAME cli.test_suite
         COMMAND $<TARGET_FILE:tensorloom> test ${CMAKE_CURRENT_SOURCE_DIR}/suite --report test_suite_report --threads 2)
set_tests_properties(cli.test_suite PROPERTIES PASS_REGULAR_EXPRESSION "^.*[1-9][0-9]* passed, 0 failed")
# A render says how it was made (info IMAGE.exr) and is made again from that alone (render --from),
# the committed references of the suite included (tests/cli/render_from.sh).
add_test(NAME cli.render_from
         COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/cli/render_from.sh $<TARGET_FILE:tensorloom> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.render_from PROPERTIES PASS_REGULAR_EXPRESSION "render-from-ok")
# A suite with one failing test; its HTML report read by headless Chromium (the DOM after the
# page's script ran) and a screenshot taken (tests/cli/suite_report_browser.py).
add_test(NAME cli.suite_report_browser
         COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/cli/suite_report_browser.py $<TARGET_FILE:tensorloom> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.suite_report_browser PROPERTIES PASS_REGULAR_EXPRESSION "suite-report-browser-ok")

# No partial outputs: SIGINT mid-render exits 130, leaves the previous file and no temporary;
# a file size limit (as a full disk) fails with exit 2 the same way.
add_test(NAME cli.render_interrupt_leaves_previous_output
         COMMAND sh -c "rm -rf intr && mkdir intr && cd intr && echo previous > out.exr && ($<TARGET_FILE:tensorloom> render ${PROJECT_SOURCE_DIR}/scenes/default.json --size 6000x6000 --cache-dir ../cache_cli_render_interrupt_leaves_previous_output -q -o out.exr -o out.png & pid=$!; sleep 2; kill -INT $pid; wait $pid; echo exit-status-$?) && grep -q previous out.exr && test ! -e out.png && test -z \"$(ls | grep tmp)\" && echo clean")
set_tests_properties(cli.render_interrupt_leaves_previous_output PROPERTIES PASS_REGULAR_EXPRESSION "exit-status-130.*clean")
add_test(NAME cli.render_full_disk_leaves_previous_output
         COMMAND sh -c "rm -rf fsz && mkdir fsz && cd fsz && echo previous > big.exr && prlimit --fsize=300000 $<TARGET_FILE:tensorloom> render ${PROJECT_SOURCE_DIR}/scenes/default.json --size 1200x1200 --cache-dir ../cache_cli_render_full_disk_leaves_previous_output -o big.exr 2>&1; echo exit-status-$? && grep -q previous big.exr && test -z \"$(ls | grep tmp)\" && echo clean")
set_tests_properties(cli.render_full_disk_leaves_previous_output PROPERTIES PASS_REGULAR_EXPRESSION "File too large.*exit-status-2.*clean")
# The same for a PNG: libpng's writer (core/png_file.h) reports the failed write with the
# system's reason; the file is also checked for PNG's end chunk before it takes the final name
# (issue 34: OpenImageIO's writer reported nothing).
add_test(NAME cli.render_full_disk_png_leaves_previous_output
         COMMAND sh -c "rm -rf fszp && mkdir fszp && cd fszp && echo previous > big.png && prlimit --fsize=100000 $<TARGET_FILE:tensorloom> render ${PROJECT_SOURCE_DIR}/scenes/default.json --size 512x0 --no-cache -o big.png 2>&1; echo exit-status-$? && grep -q previous big.png && test -z \"$(ls | grep tmp)\" && echo clean")
set_tests_properties(cli.render_full_disk_png_leaves_previous_output PROPERTIES PASS_REGULAR_EXPRESSION "big.png: cannot write the preview: writing the file failed: File too large.*exit-status-2.*clean")
add_test(NAME cli.render_limits
         COMMAND sh -c "$<TARGET_FILE:tensorloom> render ${PROJECT_SOURCE_DIR}/scenes/default.json --size 100000x100000 -o never.exr 2>&1; echo exit-status-$?")
set_tests_properties(cli.render_limits PROPERTIES PASS_REGULAR_EXPRESSION "more than the limit.*--max-pixels.*exit-status-2")

# The fuzz targets' bodies over tests/data/fuzz/ (findings and hand-made hard cases).
tensorloom_test(test_fuzz_inputs fuzz/test_fuzz_inputs.cpp)
target_include_directories(test_fuzz_inputs PRIVATE ${PROJECT_SOURCE_DIR}/tools)
target_link_libraries(test_fuzz_inputs PRIVATE tl_sources tl_scene tl_cells tl_segmentation)
# A scene whose field is a file (written by `tensorloom field`) renders exactly like the same
# built-in field: the .vtu keeps every bit of the tensors, so the two PNGs are identical.
# A field with no stress level is refused before the segmentation: nothing reaches the cache.
add_test(NAME cli.zero_field_refused_before_segmentation
         COMMAND sh -c "rm -rf cache_zero_field; $<TARGET_FILE:tensorloom> render ${PROJECT_SOURCE_DIR}/scenes/default.json --size 16x16 --cache-dir cache_zero_field --set \"field={\\\"file\\\": \\\"${CMAKE_CURRENT_SOURCE_DIR}/data/vtk/zero_stress.vtk\\\"}\" -o zero_field.png 2>&1; echo exit=$?; echo cached=$(ls cache_zero_field 2>/dev/null | wc -l)")
set_tests_properties(cli.zero_field_refused_before_segmentation PROPERTIES PASS_REGULAR_EXPRESSION "zero almost everywhere.*exit=2.*cached=0")
add_test(NAME cli.render_field_file
         COMMAND sh -c "R='$<TARGET_FILE:tensorloom> render ${PROJECT_SOURCE_DIR}/scenes/default.json --size 48x48 --spp 1 --cache-dir cache_cli_render_field_file' && $<TARGET_FILE:tensorloom> field --resolution 33 -q -o render_field.vtu && $R --set \"field={\\\"file\\\": \\\"$(pwd)/render_field.vtu\\\"}\" -o render_field.exr -o render_field.png && $R -q --set 'field.builtin.resolution=\"33\"' -o render_builtin.png && exrheader render_field.exr && idiff -fail 0 -warn 0 render_builtin.png render_field.png")
set_tests_properties(cli.render_field_file PROPERTIES PASS_REGULAR_EXPRESSION "render_field.vtu: [0-9]+ cells.*cell.id, 32-bit unsigned integer.*PASS")

# The Python module (docs/python.md): its pytest suite against the command (tests/python), the
# import from the build tree as the README says, and the package `cmake --install` installs.
if(TENSORLOOM_PYTHON)
  add_test(NAME python.pytest
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python.pytest PROPERTIES
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR};TENSORLOOM_BIN=$<TARGET_FILE:tensorloom>;TENSORLOOM_CACHE=${CMAKE_CURRENT_BINARY_DIR}/cache_python_pytest"
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    PASS_REGULAR_EXPRESSION "[1-9][0-9]* passed"
    FAIL_REGULAR_EXPRESSION "failed|error|skipped")
  add_test(NAME python.import_from_build_tree
           COMMAND ${Python3_EXECUTABLE} -c "import tensorloom; print('imported', tensorloom.__version__, tensorloom.__file__)"
           WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  set_tests_properties(python.import_from_build_tree PROPERTIES
    PASS_REGULAR_EXPRESSION "imported ${PROJECT_VERSION} ${CMAKE_BINARY_DIR}/tensorloom/__init__.py")
  add_test(NAME python.installed_package
           COMMAND sh -c "rm -rf py_install && cmake --install ${CMAKE_BINARY_DIR} --prefix py_install > /dev/null && cd /tmp && PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR}/py_install/${TENSORLOOM_PYTHON_INSTALL_DIR} TENSORLOOM_CACHE=${CMAKE_CURRENT_BINARY_DIR}/cache_python_installed ${Python3_EXECUTABLE} -c \"import tensorloom as tl; i = tl.render({'field': {'builtin': {'resolution': '17'}}, 'film': {'width': 32, 'spp': 1}}); print('installed', tl.__file__, i.rgba.shape)\" && test -x py_install/bin/tensorloom")
  set_tests_properties(python.installed_package PROPERTIES
    PASS_REGULAR_EXPRESSION "installed ${CMAKE_CURRENT_BINARY_DIR}/py_install/${TENSORLOOM_PYTHON_INSTALL_DIR}/tensorloom/__init__.py \\(32, 32, 4\\)")
endif()

# Start-up (issue 37): OpenImageIO is a plugin opened at the first TIFF or image read
# (core/image_files.h); `--version`, an EXR-only render and a PNG (written by libpng,
# core/png_file.h) never load it, a TIFF does.
# (Release builds: the sanitizer builds link the plugin in, src/CMakeLists.txt.)
if(NOT TENSORLOOM_SANITIZE)
add_test(NAME cli.exr_and_png_load_no_openimageio
         COMMAND sh -c "rm -rf noiio && mkdir noiio && cd noiio && S=${PROJECT_SOURCE_DIR}/tests/suite/two-point-stripes.json && LD_DEBUG=files $<TARGET_FILE:tensorloom> --version 2> version.log && LD_DEBUG=files $<TARGET_FILE:tensorloom> render $S --cache-dir ../cache_cli_noiio -q -o a.exr 2> exr.log && LD_DEBUG=files $<TARGET_FILE:tensorloom> render $S --cache-dir ../cache_cli_noiio -q -o a.png 2> png.log && LD_DEBUG=files $<TARGET_FILE:tensorloom> render $S --cache-dir ../cache_cli_noiio -q -o a.tif 2> tif.log && ! grep -q libOpenImageIO version.log && ! grep -q libOpenImageIO exr.log && ! grep -q libOpenImageIO png.log && grep -q libtensorloom-images tif.log && grep -q libOpenImageIO tif.log && test -s a.exr && test -s a.png && test -s a.tif && echo loads-openimageio-only-for-tiff")
set_tests_properties(cli.exr_and_png_load_no_openimageio PROPERTIES PASS_REGULAR_EXPRESSION "loads-openimageio-only-for-tiff")
endif()
