#include "swapchain.hpp"

#include <algorithm>
#include <string>

namespace {

VkSurfaceFormatKHR chooseFormat(const WindowDevice& device) {
  uint32_t count = 0;
  vkGetPhysicalDeviceSurfaceFormatsKHR(device.physicalDevice, device.surface, &count, nullptr);
  std::vector<VkSurfaceFormatKHR> formats(count);
  vkGetPhysicalDeviceSurfaceFormatsKHR(device.physicalDevice, device.surface, &count, formats.data());
  for (const VkSurfaceFormatKHR& format : formats) {  // sRGB encoding on store, as Prism's display image
    if ((format.format == VK_FORMAT_B8G8R8A8_SRGB || format.format == VK_FORMAT_R8G8B8A8_SRGB) &&
        format.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR)
      return format;
  }
  return formats.front();
}

VkPresentModeKHR choosePresentMode(const WindowDevice& device, bool vsync) {
  if (vsync) return VK_PRESENT_MODE_FIFO_KHR;  // always there
  uint32_t count = 0;
  vkGetPhysicalDeviceSurfacePresentModesKHR(device.physicalDevice, device.surface, &count, nullptr);
  std::vector<VkPresentModeKHR> modes(count);
  vkGetPhysicalDeviceSurfacePresentModesKHR(device.physicalDevice, device.surface, &count, modes.data());
  for (VkPresentModeKHR wanted : {VK_PRESENT_MODE_MAILBOX_KHR, VK_PRESENT_MODE_IMMEDIATE_KHR}) {
    if (std::find(modes.begin(), modes.end(), wanted) != modes.end()) return wanted;
  }
  return VK_PRESENT_MODE_FIFO_KHR;
}

}  // namespace

bool Swapchain::create(const WindowDevice& device, VkExtent2D wanted, bool vsync, uint32_t framesInFlight) {
  VkSurfaceCapabilitiesKHR caps;
  check(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(device.physicalDevice, device.surface, &caps),
        "vkGetPhysicalDeviceSurfaceCapabilitiesKHR");
  VkExtent2D size = caps.currentExtent.width != ~0u ? caps.currentExtent : wanted;
  size.width = std::clamp(size.width, caps.minImageExtent.width, caps.maxImageExtent.width);
  size.height = std::clamp(size.height, caps.minImageExtent.height, caps.maxImageExtent.height);
  const VkSwapchainKHR old = handle;
  if (size.width == 0 || size.height == 0 || wanted.width == 0 || wanted.height == 0) {
    destroy(device);
    return false;
  }
  const VkSurfaceFormatKHR surfaceFormat = chooseFormat(device);
  // One image more than the frames in flight, so acquiring never waits on the display.
  minImages = std::max(caps.minImageCount, framesInFlight + 1);
  if (caps.maxImageCount != 0) minImages = std::min(minImages, caps.maxImageCount);
  usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT |
          (caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_SRC_BIT);
  VkSwapchainCreateInfoKHR info{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
  info.surface = device.surface;
  info.minImageCount = minImages;
  info.imageFormat = surfaceFormat.format;
  info.imageColorSpace = surfaceFormat.colorSpace;
  info.imageExtent = size;
  info.imageArrayLayers = 1;
  info.imageUsage = usage;
  info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
  info.preTransform = caps.currentTransform;
  info.compositeAlpha = VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
  info.presentMode = choosePresentMode(device, vsync);
  info.clipped = VK_TRUE;
  info.oldSwapchain = old;
  VkSwapchainKHR made = VK_NULL_HANDLE;
  check(vkCreateSwapchainKHR(device.device, &info, nullptr, &made), "vkCreateSwapchainKHR");
  destroy(device);  // the old one retires once the new one exists (the caller waited for the device)
  handle = made;
  format = surfaceFormat.format;
  extent = size;
  nameObject(device, VK_OBJECT_TYPE_SWAPCHAIN_KHR, uint64_t(handle), "viewer.swapchain");
  uint32_t count = 0;
  vkGetSwapchainImagesKHR(device.device, handle, &count, nullptr);
  images.resize(count);
  vkGetSwapchainImagesKHR(device.device, handle, &count, images.data());
  for (uint32_t i = 0; i < count; ++i) {
    const std::string name = "viewer.swapchain." + std::to_string(i);
    nameObject(device, VK_OBJECT_TYPE_IMAGE, uint64_t(images[i]), name.c_str());
    VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    view.image = images[i];
    view.viewType = VK_IMAGE_VIEW_TYPE_2D;
    view.format = format;
    view.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    views.push_back(VK_NULL_HANDLE);
    check(vkCreateImageView(device.device, &view, nullptr, &views.back()), "vkCreateImageView");
    nameObject(device, VK_OBJECT_TYPE_IMAGE_VIEW, uint64_t(views.back()), name.c_str());
    VkSemaphoreCreateInfo semaphore{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    renderDone.push_back(VK_NULL_HANDLE);
    check(vkCreateSemaphore(device.device, &semaphore, nullptr, &renderDone.back()), "vkCreateSemaphore");
    nameObject(device, VK_OBJECT_TYPE_SEMAPHORE, uint64_t(renderDone.back()), (name + ".rendered").c_str());
  }
  return true;
}

void Swapchain::destroy(const WindowDevice& device) {
  for (VkImageView view : views) vkDestroyImageView(device.device, view, nullptr);
  for (VkSemaphore semaphore : renderDone) vkDestroySemaphore(device.device, semaphore, nullptr);
  if (handle != VK_NULL_HANDLE) vkDestroySwapchainKHR(device.device, handle, nullptr);
  views.clear(), renderDone.clear(), images.clear();
  handle = VK_NULL_HANDLE;
  extent = {0, 0};
}
