# prism-viewer: GLFW + Dear ImGui (Debian's libimgui-dev 1.86: libimgui.a holds the GLFW and
# Vulkan backends) on Prism's public API.
# (cmake/PrismDependencies.cmake finds them.)
add_executable(prism-viewer
  main.cpp camera_control.cpp frame_renderer.cpp frame_stats.cpp graph_panel.cpp panels.cpp swapchain.cpp
  ui_layer.cpp viewer.cpp viewer_options.cpp viewer_scene.cpp window_device.cpp)
target_link_libraries(prism-viewer PRIVATE Prism::prism prism_sample_common glm::glm PkgConfig::imgui glfw
                                           Vulkan::Vulkan)
prism_set_warnings(prism-viewer)
