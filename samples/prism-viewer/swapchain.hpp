// The window's swapchain: made for the framebuffer's size, remade on resize, out-of-date
// or suboptimal presents, and absent while the window is minimised (0 x 0). Its images
// are B8G8R8A8_SRGB on lavapipe's X11 surfaces, so the frame's RGBA8 display image is
// blitted onto them; they carry TRANSFER_SRC for screenshots.
#pragma once

#include <vector>

#include "window_device.hpp"

struct Swapchain {
  VkSwapchainKHR handle = VK_NULL_HANDLE;
  VkFormat format = VK_FORMAT_UNDEFINED;
  VkExtent2D extent{0, 0};
  VkImageUsageFlags usage = 0;
  std::vector<VkImage> images;
  std::vector<VkImageView> views;        // the UI's framebuffers use them
  std::vector<VkSemaphore> renderDone;   // per image: the frame that drew it, before its present
  uint32_t minImages = 0;

  bool valid() const { return handle != VK_NULL_HANDLE; }
  // (Re)makes it for `extent` (the framebuffer's); false (and no swapchain) for 0 x 0.
  bool create(const WindowDevice& device, VkExtent2D extent, bool vsync, uint32_t framesInFlight);
  void destroy(const WindowDevice& device);
};
