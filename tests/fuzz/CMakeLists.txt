# Fuzz targets for the loaders (seed corpora in corpus/<target>). With PRISM_FUZZ (the
# fuzz preset, clang) each is a libFuzzer binary under ASan + UBSan; otherwise each
# replays its corpus under ctest, so the harnesses and seeds are checked on every build.
#
# The fuzz build links only the core layer (the image readers) and compiles the glTF
# loader's sources into its target: clang 14 lacks std::source_location, which the frame
# graph's headers use, and the loaders need none of it.
set(PRISM_FUZZ_TARGETS gltf exr hdr ktx2 png)
set(PRISM_FUZZ_SECONDS 30 CACHE STRING "How long each fuzz.run test fuzzes its target")
set(PRISM_GLTF_LOADER_SOURCES
  ${PROJECT_SOURCE_DIR}/engine/src/scene/accessor_span.cpp
  ${PROJECT_SOURCE_DIR}/engine/src/scene/gltf_checks.cpp
  ${PROJECT_SOURCE_DIR}/engine/src/scene/gltf_loader.cpp
  ${PROJECT_SOURCE_DIR}/engine/src/scene/gltf_materials.cpp
  ${PROJECT_SOURCE_DIR}/engine/src/scene/gltf_screen.cpp
  ${PROJECT_SOURCE_DIR}/engine/src/scene/confined_files.cpp
  ${PROJECT_SOURCE_DIR}/engine/src/scene/tangents.cpp
  ${PROJECT_SOURCE_DIR}/engine/src/scene/bounds.cpp)
if(PRISM_FUZZ)
  # stb_image and tinygltf compile once (a minute each under the sanitizers), not per target.
  add_library(prism_fuzz_implementations OBJECT fuzz_implementations.cpp)
  target_link_libraries(prism_fuzz_implementations PRIVATE PkgConfig::stb)
endif()
foreach(target IN LISTS PRISM_FUZZ_TARGETS)
  if(PRISM_FUZZ)
    # `ctest -L fuzz` (the fuzz workflow, in CI): a short run of each target. New inputs go
    # to found/<target> in the build tree; the seed corpus is only read.
    set(found ${CMAKE_CURRENT_BINARY_DIR}/found/${target})
    file(MAKE_DIRECTORY ${found} ${CMAKE_CURRENT_BINARY_DIR}/artifacts)
    set(dictionary "")
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${target}.dict)
      set(dictionary -dict=${CMAKE_CURRENT_SOURCE_DIR}/${target}.dict)
    endif()
    add_test(NAME fuzz.run.${target}
             COMMAND prism_fuzz_${target} ${found} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target} ${dictionary}
                     -max_total_time=${PRISM_FUZZ_SECONDS} -seed=1 -timeout=25 -rss_limit_mb=2048
                     -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/artifacts/${target}- -print_final_stats=1)
    set_tests_properties(fuzz.run.${target} PROPERTIES LABELS fuzz)
    add_executable(prism_fuzz_${target} fuzz_${target}.cpp $<TARGET_OBJECTS:prism_fuzz_implementations>)
    target_link_options(prism_fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(prism_fuzz_${target} PRIVATE prism_core PkgConfig::stb)
    if(target STREQUAL "gltf")
      target_sources(prism_fuzz_${target} PRIVATE ${PRISM_GLTF_LOADER_SOURCES})
      foreach(layer graph passes scene)
        target_include_directories(prism_fuzz_${target} PRIVATE ${PROJECT_BINARY_DIR}/layers/${layer}/include
                                                                 ${PROJECT_BINARY_DIR}/layers/${layer}/src)
      endforeach()
    endif()
  else()
    add_executable(prism_fuzz_${target} fuzz_${target}.cpp replay_main.cpp)
    target_link_libraries(prism_fuzz_${target} PRIVATE prism_internal)
    add_test(NAME fuzz.replay.${target} COMMAND prism_fuzz_${target} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
    set_tests_properties(fuzz.replay.${target} PROPERTIES LABELS unit)
    if(PRISM_SANITIZE)
      set_tests_properties(fuzz.replay.${target} PROPERTIES ENVIRONMENT ASAN_OPTIONS=detect_leaks=1)
    endif()
  endif()
  target_include_directories(prism_fuzz_${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endforeach()
