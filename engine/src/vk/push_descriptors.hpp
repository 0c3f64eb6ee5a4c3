// Descriptors pushed straight into the command buffer (VK_KHR_push_descriptor): a
// pass binds what it uses per dispatch and keeps no pools or sets between frames.
#pragma once

#include <vulkan/vulkan.h>

#include <array>
#include <cstdint>

#include "prism/context.hpp"

namespace prism::vk {

class PushDescriptors {
 public:
  static constexpr uint32_t kMaxBindings = 32;  // the spec's minimum maxPushDescriptors

  PushDescriptors& storageImage(uint32_t binding, VkImageView view);
  PushDescriptors& sampledImage(uint32_t binding, VkImageView view, VkSampler sampler);
  PushDescriptors& storageBuffer(uint32_t binding, VkBuffer buffer, VkDeviceSize offset = 0,
                                 VkDeviceSize size = VK_WHOLE_SIZE);
  PushDescriptors& uniformBuffer(uint32_t binding, VkBuffer buffer, VkDeviceSize offset = 0,
                                 VkDeviceSize size = VK_WHOLE_SIZE);

  // Pushes everything added to set `set` of `layout`.
  void push(vk::ContextState& state, VkCommandBuffer commands, VkPipelineBindPoint bindPoint,
            VkPipelineLayout layout, uint32_t set = 0) const;

 private:
  VkWriteDescriptorSet& add(uint32_t binding, VkDescriptorType type);
  std::array<VkWriteDescriptorSet, kMaxBindings> writes_{};
  std::array<VkDescriptorImageInfo, kMaxBindings> images_{};
  std::array<VkDescriptorBufferInfo, kMaxBindings> buffers_{};
  uint32_t count_ = 0;
};

}  // namespace prism::vk
