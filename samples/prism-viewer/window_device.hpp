// The viewer's Vulkan, owned as a windowed host owns it: the instance with the window
// system's surface extensions (and, with --validation, the validation layer with
// synchronization validation, its messages counted), the GLFW window's surface, a device
// with Prism's requirements plus VK_KHR_swapchain, one graphics queue that presents.
#pragma once

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

struct WindowDevice {
  VkInstance instance = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
  VkSurfaceKHR surface = VK_NULL_HANDLE;
  VkPhysicalDevice physicalDevice = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  VkQueue queue = VK_NULL_HANDLE;
  uint32_t queueFamily = 0;
  VkCommandPool commandPool = VK_NULL_HANDLE;
  PFN_vkSetDebugUtilsObjectNameEXT setObjectName = nullptr;
  bool validation = false;
  std::atomic<uint32_t> validationMessages{0};
  // What the device was created with, for Context::createFromHost (HostContextInfo's
  // enabledFeatureChain and enabledExtensions): Vulkan cannot be asked afterwards.
  VkPhysicalDeviceVulkan13Features enabled13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  VkPhysicalDeviceVulkan12Features enabled12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES,
                                             &enabled13};
  VkPhysicalDeviceVulkan11Features enabled11{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_1_FEATURES,
                                             &enabled12};
  VkPhysicalDeviceFeatures2 enabledFeatures{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &enabled11};
  std::vector<const char*> enabledExtensions;

  // An empty string on success, else what failed. `deviceName`: a substring of the
  // device's name ("llvmpipe"), empty for the first device that can present.
  std::string create(GLFWwindow* window, bool withValidation, const std::string& deviceName);
  void destroy();
  uint32_t memoryType(uint32_t allowed, VkMemoryPropertyFlags properties) const;
};

// A buffer the viewer owns (per-frame constants, readback), host-visible and mapped.
struct MappedBuffer {
  VkBuffer buffer = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkDeviceSize size = 0;
  void* mapped = nullptr;
};
MappedBuffer createMappedBuffer(const WindowDevice& device, VkDeviceSize size, VkBufferUsageFlags usage,
                                const char* name);
void destroyBuffer(const WindowDevice& device, MappedBuffer& buffer);

// Names a viewer-owned object for validation messages and captures.
void nameObject(const WindowDevice& device, VkObjectType type, uint64_t handle, const char* name);

// Records `record` into a one-time command buffer, submits it and waits (loads only).
void submitAndWait(const WindowDevice& device, const std::function<void(VkCommandBuffer)>& record);

// Exits with a message naming the call when `result` is an error.
void check(VkResult result, const char* what);
