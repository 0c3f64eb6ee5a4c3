# Prism is five one-way layers, each a static library that links only the layers below
# it and sees only their headers:
#   core (vk, image, math) -> graph -> passes (passes, ibl) -> scene -> render
# Prism::prism is the one target a host links (every layer).
#
# Every source folder sits side by side in src/, so "src" cannot be an include root (it
# would show every layer to every other). Each layer gets a root of its own in the build
# tree instead: links to its folders of src/ and to its public headers in include/prism.
# An upward include ("vk/x.cpp" including "graph/...") then fails to compile; the
# layering tests in tests/layering prove it.

# prism_add_layer(<name> DIRS <src folders/files> PUBLIC <include/prism entries>
#                 SOURCES <files> LINK <lower layers> [PRIVATE_LINK <libraries>])
function(prism_add_layer name)
  cmake_parse_arguments(ARG "" "" "DIRS;PUBLIC;SOURCES;LINK;PRIVATE_LINK" ${ARGN})
  set(root "${PROJECT_BINARY_DIR}/layers/${name}")
  file(REMOVE_RECURSE "${root}")  # links are removed, never followed
  file(MAKE_DIRECTORY "${root}/src" "${root}/include/prism")
  foreach(entry IN LISTS ARG_DIRS)
    file(CREATE_LINK "${CMAKE_CURRENT_SOURCE_DIR}/src/${entry}" "${root}/src/${entry}" SYMBOLIC)
  endforeach()
  foreach(entry IN LISTS ARG_PUBLIC)
    file(CREATE_LINK "${CMAKE_CURRENT_SOURCE_DIR}/include/prism/${entry}" "${root}/include/prism/${entry}"
         SYMBOLIC)
  endforeach()

  add_library(prism_${name} STATIC ${ARG_SOURCES})
  # Internal headers are for the layers above and Prism's own tests; an installed Prism
  # has the public headers only.
  target_include_directories(prism_${name}
    PUBLIC $<BUILD_INTERFACE:${root}/include> $<BUILD_INTERFACE:${root}/src> $<INSTALL_INTERFACE:include>)
  # Prism calls Vulkan only through its per-context dispatch table.
  target_compile_definitions(prism_${name} PRIVATE VK_NO_PROTOTYPES)
  target_link_libraries(prism_${name} PUBLIC ${ARG_LINK} PRIVATE ${ARG_PRIVATE_LINK})
  set_target_properties(prism_${name} PROPERTIES EXPORT_NAME ${name})
  set_property(GLOBAL APPEND PROPERTY PRISM_PUBLIC_INCLUDE_ROOTS "${root}/include")
  prism_set_warnings(prism_${name})
  prism_sanitizer_interface(prism_${name})
endfunction()

prism_add_layer(core
  DIRS vk image math
  PUBLIC access.hpp context.hpp image.hpp result.hpp try.hpp image math
  LINK Vulkan::Headers glm::glm
  PRIVATE_LINK Vulkan::Vulkan prism_shaders PkgConfig::stb OpenEXR::OpenEXR ZLIB::ZLIB
  SOURCES
    src/vk/access_table.cpp
    src/vk/check.cpp
    src/vk/commands.cpp
    src/vk/compute_program.cpp
    src/vk/context.cpp
    src/vk/device_features.cpp
    src/vk/debug_names.cpp
    src/vk/device_memory.cpp
    src/vk/dispatch.cpp
    src/vk/formats.cpp
    src/vk/pipelines.cpp
    src/vk/push_descriptors.cpp
    src/vk/range_allocator.cpp
    src/vk/resources.cpp
    src/vk/validation_messenger.cpp
    src/image/atomic_write.cpp
    src/image/cube_faces.cpp
    src/image/exr_cube.cpp
    src/image/exr_header_screen.cpp
    src/image/exr_io.cpp
    src/image/image_io.cpp
    src/image/input_file.cpp
    src/image/ktx2.cpp
    src/image/normal_from_height.cpp
    src/image/png_encode.cpp
    src/image/radiance_hdr.cpp
    src/image/radiance_policy.cpp
    src/image/screened_decode.cpp
    src/image/sun_extraction.cpp
    src/image/stb_input_screen.cpp
    src/math/capture_camera.cpp
    src/math/cube_map.cpp
    src/math/environment_mapping.cpp
    src/math/ggx.cpp
    src/math/optics.cpp
    src/math/probe_blend.cpp
    src/math/procedural.cpp
    src/math/sh9.cpp
    src/math/tonemap.cpp
    src/math/view_camera.cpp)

prism_add_layer(graph
  DIRS graph
  PUBLIC graph
  LINK prism_core
  SOURCES
    src/graph/barrier_planner.cpp
    src/graph/compile.cpp
    src/graph/dot_export.cpp
    src/graph/execute_one_shot.cpp
    src/graph/frame_graph.cpp
    src/graph/graph_executor.cpp
    src/graph/graph_resources.cpp
    src/graph/memory_placement.cpp
    src/graph/texture_io.cpp
    src/graph/uploaded_texture.cpp)

prism_add_layer(passes
  DIRS passes ibl
  PUBLIC passes ibl
  LINK prism_graph
  SOURCES
    src/passes/brdf_lut.cpp
    src/passes/cube_to_environment.cpp
    src/passes/cubemap_capture.cpp
    src/passes/default_textures.cpp
    src/passes/draw_probes.cpp
    src/passes/debug_triangle.cpp
    src/passes/environment_tiles.cpp
    src/passes/environment_to_cube.cpp
    src/passes/fill_pattern.cpp
    src/passes/forward.cpp
    src/passes/material.cpp
    src/passes/radiance_store.cpp
    src/passes/radiance_targets.cpp
    src/passes/scene_imports.cpp
    src/passes/irradiance_cube.cpp
    src/passes/irradiance_sh.cpp
    src/passes/linear_sampler.cpp
    src/passes/lit_view.cpp
    src/passes/mipgen.cpp
    src/passes/skybox.cpp
    src/passes/specular_prefilter.cpp
    src/passes/tonemap.cpp
    src/ibl/cube_storage.cpp
    src/ibl/probe_passes.cpp
    src/ibl/probe_scheduler.cpp
    src/ibl/probe_set.cpp)

prism_add_layer(scene
  DIRS scene
  PUBLIC scene
  LINK prism_passes
  PRIVATE_LINK TinyGLTF::TinyGLTF
  SOURCES
    src/scene/accessor_span.cpp
    src/scene/bounds.cpp
    src/scene/default_scene.cpp
    src/scene/confined_files.cpp
    src/scene/gltf_checks.cpp
    src/scene/gltf_loader.cpp
    src/scene/gltf_materials.cpp
    src/scene/gltf_screen.cpp
    src/scene/gpu_scene.cpp
    src/scene/mesh_builder.cpp
    src/scene/showcase_scene.cpp
    src/scene/tangents.cpp
    src/scene/techniques_scene.cpp
    src/scene/volume_texture.cpp)

prism_add_layer(render
  DIRS render
  PUBLIC render
  LINK prism_scene
  SOURCES
    src/render/offline_frame.cpp
    src/render/probe_bake.cpp)

# What a host (and every sample) gets: the public headers of all layers and their
# libraries, never the internal include roots.
get_property(public_roots GLOBAL PROPERTY PRISM_PUBLIC_INCLUDE_ROOTS)
add_library(prism INTERFACE)
target_include_directories(prism INTERFACE "$<BUILD_INTERFACE:${public_roots}>" $<INSTALL_INTERFACE:include>)
target_link_libraries(prism INTERFACE $<LINK_ONLY:prism_render> Vulkan::Headers glm::glm)
add_library(Prism::prism ALIAS prism)

# Prism's internals, for its own tests and benchmarks only.
add_library(prism_internal INTERFACE)
target_compile_definitions(prism_internal INTERFACE VK_NO_PROTOTYPES)
target_link_libraries(prism_internal INTERFACE prism_render prism_shaders)
