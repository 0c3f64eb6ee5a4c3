// A host engine's side of the embedding tests: its own instance (validation with
// synchronization validation, across submissions too), device, queue, command buffers and
// messenger, built the way an engine would. Prism gets the handles (hostInfo()).
#pragma once

#include <gtest/gtest.h>

#include <vector>

#include "prism/context.hpp"
#include "vk/dispatch.hpp"
#include "vk/validation_messenger.hpp"

namespace prism::test {

class HostEngine : public ::testing::Test {
 protected:
  static constexpr uint32_t kCommandBuffers = 3;  // one per frame in flight

  void SetUp() override;
  void TearDown() override;

  HostContextInfo hostInfo() const;
  // Submits command buffer `index` (commands_[0] by default) and waits for the queue.
  void submitAndWait(uint32_t index = 0);

  vk::Dispatch vk_;
  vk::ValidationMessenger messenger_;
  VkInstance instance_ = VK_NULL_HANDLE;
  VkPhysicalDevice physicalDevice_ = VK_NULL_HANDLE;
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  VkCommandPool pool_ = VK_NULL_HANDLE;
  VkCommandBuffer commands_ = VK_NULL_HANDLE;  // commandBuffers_[0]
  std::vector<VkCommandBuffer> commandBuffers_;
  // What the device was created with, given to Prism as the host gave vkCreateDevice.
  VkPhysicalDeviceVulkan13Features v13_{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  VkPhysicalDeviceVulkan12Features v12_{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES, &v13_};
  VkPhysicalDeviceVulkan11Features v11_{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_1_FEATURES, &v12_};
  VkPhysicalDeviceFeatures2 features_{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2, &v11_};
};

}  // namespace prism::test
