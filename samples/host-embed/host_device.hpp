// The host engine's own Vulkan: instance with validation (synchronization validation,
// across submissions too) and its own messenger, a lavapipe (or first) device with the
// features Prism asks for, one queue, a command pool, and allocation callbacks that count
// what is allocated through them (the host hands them to Prism).
#pragma once

#include <vulkan/vulkan.h>

#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

struct AllocationCounter {
  std::atomic<uint64_t> allocations{0};  // pfnAllocation calls
  VkAllocationCallbacks callbacks() const;
};

struct HostDevice {
  VkInstance instance = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
  VkPhysicalDevice physicalDevice = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  VkQueue queue = VK_NULL_HANDLE;
  uint32_t queueFamily = 0;
  VkCommandPool commandPool = VK_NULL_HANDLE;
  std::atomic<uint32_t> validationMessages{0};  // errors and warnings seen by the messenger
  // What the device was created with, for Context::createFromHost (HostContextInfo's
  // enabledFeatureChain and enabledExtensions): Vulkan cannot be asked afterwards.
  VkPhysicalDeviceVulkan13Features enabled13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  VkPhysicalDeviceVulkan12Features enabled12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES,
                                             &enabled13};
  VkPhysicalDeviceVulkan11Features enabled11{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_1_FEATURES,
                                             &enabled12};
  VkPhysicalDeviceFeatures2 enabledFeatures{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &enabled11};
  std::vector<const char*> enabledExtensions;

  // Empty on success, else what failed.
  std::string create();
  void destroy();
  uint32_t memoryType(uint32_t allowed, VkMemoryPropertyFlags properties) const;
};

// Fails the program with `what` when `result` is not VK_SUCCESS.
void check(VkResult result, const char* what);

// One barrier over mip 0, layer 0 of a colour image.
void imageBarrier(VkCommandBuffer commands, VkImage image, VkImageLayout from, VkImageLayout to,
                  VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dstStage,
                  VkAccessFlags2 dstAccess);
