// A VK_EXT_debug_utils messenger that counts validation errors and warnings and keeps
// their text, so tests can fail on any message and tools can report them.
#pragma once

#include <vulkan/vulkan.h>

#include <functional>
#include <memory>
#include <mutex>
#include <string>

#include "prism/context.hpp"

namespace prism::vk {

class ValidationMessenger {
 public:
  // Fills `info` to be chained into VkInstanceCreateInfo::pNext (catches messages of
  // instance creation itself) or passed to vkCreateDebugUtilsMessengerEXT.
  void fillCreateInfo(VkDebugUtilsMessengerCreateInfoEXT& info);

  Status attach(VkInstance instance, PFN_vkGetInstanceProcAddr getInstanceProcAddr,
                const VkAllocationCallbacks* callbacks);
  void detach();
  ~ValidationMessenger() { detach(); }

  ValidationReport report() const;
  void clear();
  // Also hands each message to `forward` as it arrives (outside the messenger's lock).
  void forwardTo(std::function<void(const std::string&)> forward) { forward_ = std::move(forward); }

 private:
  static VKAPI_ATTR VkBool32 VKAPI_CALL onMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                  VkDebugUtilsMessageTypeFlagsEXT types,
                                                  const VkDebugUtilsMessengerCallbackDataEXT* data,
                                                  void* self);

  mutable std::mutex mutex_;  // the layer may call back from driver threads
  ValidationReport report_;
  std::function<void(const std::string&)> forward_;
  VkInstance instance_ = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  const VkAllocationCallbacks* callbacks_ = nullptr;
  PFN_vkDestroyDebugUtilsMessengerEXT destroy_ = nullptr;
};

}  // namespace prism::vk
