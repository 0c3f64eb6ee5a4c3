// Debug names for Vulkan objects and labels around recorded work, through
// VK_EXT_debug_utils; both do nothing when the context has it disabled.
#pragma once

#include <vulkan/vulkan.h>

#include <string_view>

#include "prism/context.hpp"

namespace prism::vk {

void setObjectName(vk::ContextState& state, VkObjectType type, uint64_t handle, std::string_view name);

template <typename Handle>
struct ObjectTypeOf;
#define PRISM_OBJECT_TYPE(Handle, Type)         \
  template <>                                   \
  struct ObjectTypeOf<Handle> {                 \
    static constexpr VkObjectType value = Type; \
  };
PRISM_OBJECT_TYPE(VkBuffer, VK_OBJECT_TYPE_BUFFER)
PRISM_OBJECT_TYPE(VkImage, VK_OBJECT_TYPE_IMAGE)
PRISM_OBJECT_TYPE(VkImageView, VK_OBJECT_TYPE_IMAGE_VIEW)
PRISM_OBJECT_TYPE(VkSampler, VK_OBJECT_TYPE_SAMPLER)
PRISM_OBJECT_TYPE(VkDeviceMemory, VK_OBJECT_TYPE_DEVICE_MEMORY)
PRISM_OBJECT_TYPE(VkShaderModule, VK_OBJECT_TYPE_SHADER_MODULE)
PRISM_OBJECT_TYPE(VkPipeline, VK_OBJECT_TYPE_PIPELINE)
PRISM_OBJECT_TYPE(VkPipelineLayout, VK_OBJECT_TYPE_PIPELINE_LAYOUT)
PRISM_OBJECT_TYPE(VkDescriptorSetLayout, VK_OBJECT_TYPE_DESCRIPTOR_SET_LAYOUT)
PRISM_OBJECT_TYPE(VkDescriptorPool, VK_OBJECT_TYPE_DESCRIPTOR_POOL)
PRISM_OBJECT_TYPE(VkDescriptorSet, VK_OBJECT_TYPE_DESCRIPTOR_SET)
PRISM_OBJECT_TYPE(VkCommandPool, VK_OBJECT_TYPE_COMMAND_POOL)
PRISM_OBJECT_TYPE(VkCommandBuffer, VK_OBJECT_TYPE_COMMAND_BUFFER)
PRISM_OBJECT_TYPE(VkFence, VK_OBJECT_TYPE_FENCE)
PRISM_OBJECT_TYPE(VkQueryPool, VK_OBJECT_TYPE_QUERY_POOL)
PRISM_OBJECT_TYPE(VkQueue, VK_OBJECT_TYPE_QUEUE)
PRISM_OBJECT_TYPE(VkDevice, VK_OBJECT_TYPE_DEVICE)
#undef PRISM_OBJECT_TYPE

template <typename Handle>
void setName(vk::ContextState& state, Handle handle, std::string_view name) {
  setObjectName(state, ObjectTypeOf<Handle>::value, reinterpret_cast<uint64_t>(handle), name);
}

// Opens a debug label on construction, closes it on destruction.
class DebugLabel {
 public:
  DebugLabel(vk::ContextState& state, VkCommandBuffer commands, std::string_view name);
  ~DebugLabel();
  DebugLabel(const DebugLabel&) = delete;
  DebugLabel& operator=(const DebugLabel&) = delete;

 private:
  vk::ContextState& state_;
  VkCommandBuffer commands_;
};

}  // namespace prism::vk
