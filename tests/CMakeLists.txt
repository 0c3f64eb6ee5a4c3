include(GoogleTest)

# GPU tests run on lavapipe; gpu_fixture.cpp pins it (and what makes its output
# repeatable) in the test process itself, so a test binary run by hand behaves as
# under ctest.
file(GLOB PRISM_LAVAPIPE_ICD /usr/share/vulkan/icd.d/lvp_icd*.json)
if(NOT PRISM_LAVAPIPE_ICD)
  message(FATAL_ERROR "Prism's GPU tests need lavapipe: install the Debian package 'mesa-vulkan-drivers'.")
endif()
list(GET PRISM_LAVAPIPE_ICD 0 PRISM_LAVAPIPE_ICD)

add_library(prism_test_support STATIC
  support/bake_outputs.cpp
  support/counting_allocator.cpp
  support/gpu_fixture.cpp
  support/host_engine.cpp
  support/cube_probe.cpp
  support/forward_scenes.cpp
  support/gltf_writer.cpp
  support/image_diff.cpp
  support/mock_graph_device.cpp
  support/pattern_frame.cpp
  support/photo_reference.cpp
  support/specular_study.cpp
  support/sun_sky.cpp
  support/tool_run.cpp)
target_include_directories(prism_test_support PUBLIC support)
target_compile_definitions(prism_test_support PUBLIC
  PRISM_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
  PRISM_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  PRISM_FUZZ_CORPUS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus"
  PRISM_TEST_OUTPUT_DIR="${CMAKE_BINARY_DIR}/test-output"
  PRISM_LAVAPIPE_ICD="${PRISM_LAVAPIPE_ICD}"
  PRISM_XDG_RUNTIME_DIR="${CMAKE_BINARY_DIR}/xdg-runtime")
target_link_libraries(prism_test_support PUBLIC prism_internal GTest::gtest OpenImageIO::OpenImageIO
                                                OpenEXR::OpenEXR glm::glm)
prism_set_warnings(prism_test_support)

# prism_add_test(<name> LABEL <unit|gpu|window|golden> SOURCES <file>...)
function(prism_add_test name)
  cmake_parse_arguments(ARG "" "LABEL" "SOURCES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE prism_test_support GTest::gtest_main)
  prism_set_warnings(${name})
  # One label a binary: gtest_discover_tests cannot pass a list-valued property.
  set(leaks "")
  if(PRISM_SANITIZE AND ARG_LABEL STREQUAL "unit")
    # LeakSanitizer on the CPU suites; GPU processes run without it (see PrismSanitizers.cmake).
    set(leaks ENVIRONMENT ASAN_OPTIONS=detect_leaks=1)
  endif()
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST PROPERTIES LABELS ${ARG_LABEL} ${leaks})
endfunction()

prism_add_test(prism_unit_tests LABEL unit SOURCES
  unit/accessor_span_test.cpp
  unit/atomic_write_test.cpp
  unit/cube_map_test.cpp
  unit/cube_storage_test.cpp
  unit/draw_probes_test.cpp
  unit/exr_cube_test.cpp
  unit/fuzz_finds_test.cpp
  unit/gltf_confinement_test.cpp
  unit/gltf_hostile_test.cpp
  unit/gltf_loader_test.cpp
  unit/graph_barrier_test.cpp
  unit/graph_barrier_oracle_test.cpp
  unit/graph_dot_test.cpp
  unit/graph_errors_test.cpp
  unit/graph_memory_test.cpp
  unit/image_io_test.cpp
  unit/ktx2_test.cpp
  unit/lighting_math_test.cpp
  unit/material_layout_test.cpp
  unit/memory_type_test.cpp
  unit/optics_test.cpp
  unit/procedural_test.cpp
  unit/probe_blend_test.cpp
  unit/probe_scheduler_test.cpp
  unit/range_allocator_test.cpp
  unit/result_test.cpp
  unit/shader_registry_test.cpp
  unit/sun_extraction_test.cpp
  unit/tangents_test.cpp)

prism_add_test(prism_gpu_tests LABEL gpu SOURCES
  gpu/bake_folder_tool_test.cpp
  gpu/bake_tool_test.cpp
  gpu/brdf_lut_test.cpp
  gpu/compute_pattern_test.cpp
  gpu/context_lifetime_test.cpp
  gpu/context_test.cpp
  gpu/displacement_test.cpp
  gpu/environment_conversion_test.cpp
  gpu/forward_test.cpp
  gpu/frames_in_flight_test.cpp
  gpu/glass_sphere_tool_test.cpp
  gpu/real_hdri_tool_test.cpp
  gpu/refraction_test.cpp
  gpu/graph_execution_test.cpp
  gpu/host_context_test.cpp
  gpu/hostile_pixels_tool_test.cpp
  gpu/render_tool_test.cpp
  gpu/irradiance_cube_test.cpp
  gpu/irradiance_sh_test.cpp
  gpu/memory_budget_test.cpp
  gpu/memory_test.cpp
  gpu/probe_set_test.cpp
  gpu/radiance_target_test.cpp
  gpu/cube_storage_test.cpp
  gpu/default_textures_test.cpp
  gpu/specular_prefilter_test.cpp
  gpu/sun_render_tool_test.cpp
  gpu/surface_detail_test.cpp
  gpu/texture_mapping_test.cpp
  gpu/parallax_block_test.cpp
  gpu/tonemap_test.cpp
  gpu/transfer_test.cpp
  gpu/validation_fixture_test.cpp)

# The tool tests run the real prism-bake and prism-render (and kill them mid-commit with
# an LD_PRELOAD fault injector).
add_library(prism_kill_at_rename MODULE support/kill_at_rename.cpp)
target_link_libraries(prism_kill_at_rename PRIVATE ${CMAKE_DL_LIBS})
if(TARGET prism-bake AND TARGET prism-render)
  add_dependencies(prism_gpu_tests prism-bake prism-render prism_kill_at_rename)
  target_compile_definitions(prism_gpu_tests PRIVATE PRISM_BAKE_PATH="$<TARGET_FILE:prism-bake>"
                                                     PRISM_RENDER_PATH="$<TARGET_FILE:prism-render>"
                                                     PRISM_KILL_AT_RENAME="$<TARGET_FILE:prism_kill_at_rename>")
endif()

# Golden-image tests run on lavapipe too; `ctest -L 'gpu|golden'` runs every GPU test.
prism_add_test(prism_golden_tests LABEL golden SOURCES
  gpu/cubemap_capture_test.cpp
  gpu/forward_golden_test.cpp
  gpu/triangle_test.cpp)

# prism-viewer in a window on a virtual display (xvfb-run), as a user runs it.
if(TARGET prism-viewer AND TARGET prism-render)
  prism_add_test(prism_window_tests LABEL window SOURCES window/viewer_window_test.cpp)
  add_dependencies(prism_window_tests prism-viewer prism-render)
  target_compile_definitions(prism_window_tests PRIVATE PRISM_VIEWER_PATH="$<TARGET_FILE:prism-viewer>"
                                                        PRISM_RENDER_PATH="$<TARGET_FILE:prism-render>")
endif()

add_subdirectory(layering)
add_subdirectory(fuzz)

if(PRISM_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# A host engine built against the installed package (tests/consumer/host_embed.cmake).
file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/xdg-runtime)
if(TARGET prism-render)
  add_test(NAME consumer.host_embed
           COMMAND ${CMAKE_COMMAND} -DPRISM_BUILD_DIR=${CMAKE_BINARY_DIR}
                   -DHOST_EMBED_SOURCE=${PROJECT_SOURCE_DIR}/samples/host-embed
                   -DWORK_DIR=${CMAKE_BINARY_DIR}/test-output/consumer
                   -DSCENE=${CMAKE_CURRENT_SOURCE_DIR}/data/materials_scene.gltf
                   -DPRISM_RENDER=$<TARGET_FILE:prism-render>
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/host_embed.cmake)
  set_tests_properties(consumer.host_embed PROPERTIES LABELS gpu
    ENVIRONMENT "VK_ICD_FILENAMES=${PRISM_LAVAPIPE_ICD};LP_NATIVE_VECTOR_WIDTH=256;MESA_SHADER_CACHE_DISABLE=true;XDG_RUNTIME_DIR=${CMAKE_BINARY_DIR}/xdg-runtime")
endif()

# README code blocks marked as excerpts are the code they quote (tests/consumer/readme_excerpts.cmake).
add_test(NAME readme.excerpts
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/readme_excerpts.cmake)
set_tests_properties(readme.excerpts PROPERTIES LABELS unit)
add_test(NAME samples.public_only
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/samples_public_only.cmake)
set_tests_properties(samples.public_only PROPERTIES LABELS unit)
# BENCHMARKS.md's sections (written by tools/bench.sh) are newer than what they measure.
add_test(NAME benchmarks.fresh
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/bench/benchmarks_fresh.cmake)
add_test(NAME benchmarks.fresh_sees_a_stale_section
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DSELF_TEST=ON
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/bench/benchmarks_fresh.cmake)
set_tests_properties(benchmarks.fresh benchmarks.fresh_sees_a_stale_section PROPERTIES LABELS unit
                     SKIP_REGULAR_EXPRESSION "benchmarks.fresh: skipped")
