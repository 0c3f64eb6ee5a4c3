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
namespace vk {

struct ContextState {
  Dispatch vk;
  VkInstance instance = VK_NULL_HANDLE;
  VkPhysicalDevice physicalDevice = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  VkQueue queue = VK_NULL_HANDLE;
  uint32_t queueFamilyIndex = 0;
  uint32_t queueIndex = 0;
  const VkAllocationCallbacks* callbacks = nullptr;
  VkPipelineCache pipelineCache = VK_NULL_HANDLE;
  uint64_t memoryBudget = 0;  // bytes; 0: no cap

  bool ownsDevice = false;  // headless: Prism created instance and device
  bool debugUtils = false;  // names and labels are emitted only when true
  DeviceInfo info;
  VkPhysicalDeviceProperties properties{};
  VkPhysicalDeviceMemoryProperties memoryProperties{};

  std::unique_ptr<ValidationMessenger> messenger;  // headless + validation only
  std::unique_ptr<DeviceMemory> memory;
  VkCommandPool oneShotPool = VK_NULL_HANDLE;  // headless only

  ContextState() = default;
  ContextState(const ContextState&) = delete;
  ContextState& operator=(const ContextState&) = delete;
  ~ContextState();
};

}  // namespace vk

struct ContextAccess {
  static vk::ContextState& state(Context& context) { return *context.state_; }
  static const vk::ContextState& state(const Context& context) { return *context.state_; }
};

namespace vk {
// The device state behind a Context, for Prism's own code (and tests).
inline ContextState& stateOf(Context& context) { return ContextAccess::state(context); }
inline const ContextState& stateOf(const Context& context) { return ContextAccess::state(context); }
}  // namespace vk

}  // namespace prism
