// Dear ImGui on the viewer's swapchain. libimgui-dev 1.86's Vulkan backend predates
// dynamic rendering: the UI pass begins a VkRenderPass of its own (load, store, in
// COLOR_ATTACHMENT_OPTIMAL) on a framebuffer of the swapchain image's view, which lives as
// long as the swapchain. In the frame graph the pass ("viewer.ui") is a colour write of
// the swapchain image, so the graph orders it after the present blit and before the
// present.
#pragma once

#include <vector>

#include "prism/graph/frame_graph.hpp"
#include "swapchain.hpp"
#include "window_device.hpp"

class UiLayer {
 public:
  // Makes ImGui's context, the GLFW backend (after the viewer's own callbacks, which it
  // chains) and the Vulkan backend for `swapchain`'s format.
  void create(const WindowDevice& device, GLFWwindow* window, const Swapchain& swapchain, uint32_t framesInFlight);
  void destroy();
  // The swapchain was remade: new framebuffers (the caller waited for the device).
  void swapchainChanged(const Swapchain& swapchain);

  // Starts ImGui's frame; with `deltaSeconds` > 0 that is the time step it sees (the
  // deterministic mode's), else the clock's.
  void beginFrame(float deltaSeconds);
  // Ends it; what was built is drawn by the next add().
  void endFrame();
  // Declares pass "viewer.ui" drawing the frame over swapchain image `image`.
  prism::graph::Texture add(prism::graph::FrameGraph& graph, prism::graph::Texture swapchain, uint32_t image) const;

 private:
  void createFramebuffers(const Swapchain& swapchain);
  void destroyFramebuffers();

  const WindowDevice* device_ = nullptr;
  VkRenderPass renderPass_ = VK_NULL_HANDLE;
  VkDescriptorPool descriptors_ = VK_NULL_HANDLE;
  std::vector<VkFramebuffer> framebuffers_;
  VkExtent2D extent_{0, 0};
  bool created_ = false;
};
