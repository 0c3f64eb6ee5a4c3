// Command helpers: one-shot submission (headless contexts only: a host context
// records, the host submits) and staged upload/readback of images.
#pragma once

#include <vulkan/vulkan.h>

#include <cstddef>
#include <functional>
#include <span>
#include <string_view>
#include <vector>

#include "prism/context.hpp"
#include "vk/resources.hpp"

namespace prism::vk {

// Where an image (subresource) stands: what the last use left it in.
struct ImageState {
  VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
  VkPipelineStageFlags2 stage = VK_PIPELINE_STAGE_2_NONE;
  VkAccessFlags2 access = VK_ACCESS_2_NONE;
};

// Records `record` into a fresh command buffer inside a debug label, submits it and
// waits for it to finish.
Status submitOneShot(Context::State& state, std::string_view label,
                     const std::function<void(VkCommandBuffer)>& record);

// A VkImageMemoryBarrier2 from `from` to `to` over `range` (no queue transfer).
VkImageMemoryBarrier2 makeImageBarrier(VkImage image, VkImageSubresourceRange range, const ImageState& from,
                                       const ImageState& to);

// Records one image barrier from `from` to `to` over `range`.
void imageBarrier(Context::State& state, VkCommandBuffer commands, VkImage image,
                  VkImageSubresourceRange range, const ImageState& from, const ImageState& to);

// One global memory barrier.
void memoryBarrier(Context::State& state, VkCommandBuffer commands, VkPipelineStageFlags2 srcStage,
                   VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess);

// Makes transfer writes visible to host reads after the submission's fence.
void transferToHostBarrier(Context::State& state, VkCommandBuffer commands);

// Replaces one mip of one layer with tightly packed texels; the subresource ends in `after`.
Status uploadImage(Context::State& state, const Image& image, uint32_t mip, uint32_t layer,
                   std::span<const std::byte> texels, const ImageState& after);

// Replaces the start of `buffer` with `bytes` through a staging copy; the copy is made
// visible to every later command (headless contexts).
Status uploadBuffer(Context::State& state, const Buffer& buffer, std::span<const std::byte> bytes);

// Copies one mip of one layer out, tightly packed; the subresource goes back to `current`.
Result<std::vector<std::byte>> readImage(Context::State& state, const Image& image, uint32_t mip,
                                         uint32_t layer, const ImageState& current);

}  // namespace prism::vk
