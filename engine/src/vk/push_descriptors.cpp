#include "vk/push_descriptors.hpp"

#include <cassert>

#include "vk/context_state.hpp"

namespace prism::vk {

VkWriteDescriptorSet& PushDescriptors::add(uint32_t binding, VkDescriptorType type) {
  assert(count_ < kMaxBindings);
  VkWriteDescriptorSet& write = writes_[count_];
  write = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  write.dstBinding = binding;
  write.descriptorCount = 1;
  write.descriptorType = type;
  write.pImageInfo = &images_[count_];
  write.pBufferInfo = &buffers_[count_];
  ++count_;
  return write;
}

PushDescriptors& PushDescriptors::storageImage(uint32_t binding, VkImageView view) {
  add(binding, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE);
  images_[count_ - 1] = {VK_NULL_HANDLE, view, VK_IMAGE_LAYOUT_GENERAL};
  return *this;
}

PushDescriptors& PushDescriptors::sampledImage(uint32_t binding, VkImageView view, VkSampler sampler) {
  add(binding, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER);
  images_[count_ - 1] = {sampler, view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
  return *this;
}

PushDescriptors& PushDescriptors::storageBuffer(uint32_t binding, VkBuffer buffer, VkDeviceSize offset,
                                                VkDeviceSize size) {
  add(binding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER);
  buffers_[count_ - 1] = {buffer, offset, size};
  return *this;
}

PushDescriptors& PushDescriptors::uniformBuffer(uint32_t binding, VkBuffer buffer, VkDeviceSize offset,
                                                VkDeviceSize size) {
  add(binding, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER);
  buffers_[count_ - 1] = {buffer, offset, size};
  return *this;
}

void PushDescriptors::push(vk::ContextState& state, VkCommandBuffer commands, VkPipelineBindPoint bindPoint,
                           VkPipelineLayout layout, uint32_t set) const {
  state.vk.vkCmdPushDescriptorSetKHR(commands, bindPoint, layout, set, count_, writes_.data());
}

}  // namespace prism::vk
