// What a Context holds; Prism-internal. Members are destroyed bottom-up, which is the
// order Vulkan needs (memory before device, device before instance).
#pragma once

#include <vulkan/vulkan.h>

#include <memory>

#include "prism/context.hpp"
#include "vk/device_memory.hpp"
#include "vk/dispatch.hpp"
#include "vk/validation_messenger.hpp"

namespace prism {

struct Context::State {
  vk::Dispatch vk;
  VkInstance instance = VK_NULL_HANDLE;
  VkPhysicalDevice physicalDevice = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  VkQueue queue = VK_NULL_HANDLE;
  uint32_t queueFamilyIndex = 0;
  uint32_t queueIndex = 0;
  const VkAllocationCallbacks* callbacks = nullptr;
  VkPipelineCache pipelineCache = VK_NULL_HANDLE;

  bool ownsDevice = false;  // headless: Prism created instance and device
  bool debugUtils = false;  // names and labels are emitted only when true
  DeviceInfo info;
  VkPhysicalDeviceProperties properties{};
  VkPhysicalDeviceMemoryProperties memoryProperties{};

  std::unique_ptr<vk::ValidationMessenger> messenger;  // headless + validation only
  std::unique_ptr<vk::DeviceMemory> memory;
  VkCommandPool oneShotPool = VK_NULL_HANDLE;  // headless only

  State() = default;
  State(const State&) = delete;
  State& operator=(const State&) = delete;
  ~State();
};

}  // namespace prism
