add_library(prism
  src/vk/check.cpp
  src/vk/commands.cpp
  src/vk/compute_program.cpp
  src/vk/context.cpp
  src/vk/debug_names.cpp
  src/vk/device_memory.cpp
  src/vk/dispatch.cpp
  src/vk/formats.cpp
  src/vk/pipelines.cpp
  src/vk/push_descriptors.cpp
  src/vk/range_allocator.cpp
  src/vk/resources.cpp
  src/vk/texture_io.cpp
  src/vk/validation_messenger.cpp
  src/graph/access_table.cpp
  src/graph/barrier_planner.cpp
  src/graph/compile.cpp
  src/graph/dot_export.cpp
  src/graph/execute_one_shot.cpp
  src/graph/graph_executor.cpp
  src/graph/graph_resources.cpp
  src/graph/frame_graph.cpp
  src/graph/memory_placement.cpp
  src/ibl/probe_passes.cpp
  src/image/atomic_write.cpp
  src/image/cube_faces.cpp
  src/image/exr_cube.cpp
  src/image/exr_io.cpp
  src/math/capture_camera.cpp
  src/math/cube_map.cpp
  src/math/ggx.cpp
  src/math/optics.cpp
  src/math/procedural.cpp
  src/math/sh9.cpp
  src/math/environment_mapping.cpp
  src/math/tonemap.cpp
  src/math/view_camera.cpp
  src/image/image_io.cpp
  src/image/ktx2.cpp
  src/image/normal_from_height.cpp
  src/image/png_encode.cpp
  src/image/radiance_hdr.cpp
  src/passes/brdf_lut.cpp
  src/passes/cube_to_environment.cpp
  src/passes/cubemap_capture.cpp
  src/passes/debug_triangle.cpp
  src/passes/environment_tiles.cpp
  src/passes/environment_to_cube.cpp
  src/passes/fill_pattern.cpp
  src/passes/forward.cpp
  src/passes/irradiance_cube.cpp
  src/passes/irradiance_sh.cpp
  src/passes/linear_sampler.cpp
  src/passes/mipgen.cpp
  src/passes/skybox.cpp
  src/passes/specular_prefilter.cpp
  src/passes/tonemap.cpp
  src/render/offline_frame.cpp
  src/scene/bounds.cpp
  src/scene/default_scene.cpp
  src/scene/gltf_loader.cpp
  src/scene/gpu_scene.cpp
  src/scene/mesh_builder.cpp
  src/scene/showcase_scene.cpp
  src/scene/tangents.cpp
  src/scene/techniques_scene.cpp
  src/scene/volume_texture.cpp)
add_library(Prism::prism ALIAS prism)

target_include_directories(prism
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
# Prism calls Vulkan only through its per-context dispatch table.
target_compile_definitions(prism PRIVATE VK_NO_PROTOTYPES)
target_link_libraries(prism
  PUBLIC Vulkan::Headers
  PRIVATE Vulkan::Vulkan prism_shaders PkgConfig::stb OpenEXR::OpenEXR ZLIB::ZLIB TinyGLTF::TinyGLTF glm::glm)
prism_set_warnings(prism)

# Prism's internals, for its own tests, benchmarks and samples only.
add_library(prism_internal INTERFACE)
target_include_directories(prism_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_definitions(prism_internal INTERFACE VK_NO_PROTOTYPES)
target_link_libraries(prism_internal INTERFACE prism prism_shaders)
