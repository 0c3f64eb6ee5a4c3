// Command helpers: one-shot submission (headless contexts only: a host context
// records, the host submits) and staged upload/readback of images.
#pragma once

#include <vulkan/vulkan.h>

#include <cstddef>
#include <functional>
#include <span>
#include <string_view>
#include <vector>

#include "prism/access.hpp"
#include "prism/context.hpp"
#include "vk/resources.hpp"

namespace prism::vk {

// Records `record` into a fresh command buffer inside a debug label, submits it and
// waits for it to finish.
Status submitOneShot(vk::ContextState& state, std::string_view label,
                     const std::function<void(VkCommandBuffer)>& record);

// A VkImageMemoryBarrier2 from `from` to `to` over `range` (no queue transfer).
VkImageMemoryBarrier2 makeImageBarrier(VkImage image, VkImageSubresourceRange range,
                                       const ResourceState& from, const ResourceState& to);

// Records one image barrier from `from` to `to` over `range`.
void imageBarrier(vk::ContextState& state, VkCommandBuffer commands, VkImage image,
                  VkImageSubresourceRange range, const ResourceState& from, const ResourceState& to);

// One global memory barrier.
void memoryBarrier(vk::ContextState& state, VkCommandBuffer commands, VkPipelineStageFlags2 srcStage,
                   VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess);

// Makes transfer writes visible to host reads after the submission's fence.
void transferToHostBarrier(vk::ContextState& state, VkCommandBuffer commands);

// Replaces one mip of one layer with tightly packed texels; the subresource ends in `after`.
Status uploadImage(vk::ContextState& state, const Image& image, uint32_t mip, uint32_t layer,
                   std::span<const std::byte> texels, const ResourceState& after);

// Replaces the start of `buffer` with `bytes` through a staging copy; the copy is made
// visible to every later command (headless contexts).
Status uploadBuffer(vk::ContextState& state, const Buffer& buffer, std::span<const std::byte> bytes);

// The same two uploads recorded into `commands` (any context: a host's command buffer),
// their staging buffers appended to `staging`, which must outlive the submission. The
// buffer copy is made visible to every later command of the queue.
Status recordImageUpload(vk::ContextState& state, VkCommandBuffer commands, const Image& image, uint32_t mip,
                         uint32_t layer, std::span<const std::byte> texels, const ResourceState& after,
                         std::vector<Buffer>& staging);
Status recordBufferUpload(vk::ContextState& state, VkCommandBuffer commands, const Buffer& buffer,
                          std::span<const std::byte> bytes, std::vector<Buffer>& staging);

// Copies one mip of one layer out, tightly packed; the subresource goes back to `current`.
Result<std::vector<std::byte>> readImage(vk::ContextState& state, const Image& image, uint32_t mip,
                                         uint32_t layer, const ResourceState& current);

}  // namespace prism::vk
