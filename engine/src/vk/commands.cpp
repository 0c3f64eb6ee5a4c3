#include "vk/commands.hpp"

#include <cstring>
#include <string>

#include "prism/access.hpp"
#include "vk/check.hpp"
#include "vk/context_state.hpp"
#include "vk/debug_names.hpp"
#include "vk/formats.hpp"

namespace prism::vk {
namespace {

// Stage/access/layout come from the one access table.
const ResourceState kTransferDst = stateAfter(accessInfo(Access::TransferDst));
const ResourceState kTransferSrc = stateAfter(accessInfo(Access::TransferSrc));

VkExtent3D mipExtent(const ImageDesc& desc, uint32_t mip) {
  return {std::max(1u, desc.extent.width >> mip), std::max(1u, desc.extent.height >> mip),
          std::max(1u, desc.extent.depth >> mip)};
}

Result<VkDeviceSize> subresourceBytes(const Image& image, uint32_t mip, uint32_t layer) {
  const ImageDesc& desc = image.desc();
  if (mip >= desc.mipLevels || layer >= desc.arrayLayers) {
    return Error{"subresource mip " + std::to_string(mip) + " layer " + std::to_string(layer) +
                 " is outside the image (" + std::to_string(desc.mipLevels) + " mips, " +
                 std::to_string(desc.arrayLayers) + " layers)"};
  }
  const uint32_t texelBytes = bytesPerTexel(desc.format);
  if (texelBytes == 0) return Error{"format " + std::to_string(desc.format) + " has no known texel size"};
  const VkExtent3D extent = mipExtent(desc, mip);
  return VkDeviceSize(extent.width) * extent.height * extent.depth * texelBytes;
}

VkBufferImageCopy copyRegion(const Image& image, uint32_t mip, uint32_t layer) {
  VkBufferImageCopy region{};
  region.imageSubresource = {aspectOf(image.desc().format), mip, layer, 1};
  region.imageExtent = mipExtent(image.desc(), mip);
  return region;
}

}  // namespace

Status submitOneShot(vk::ContextState& state, std::string_view label,
                     const std::function<void(VkCommandBuffer)>& record) {
  if (!state.ownsDevice) {
    return Error{std::string(label) +
                 ": one-shot submission needs a headless context "
                 "(a host context only records; the host submits)"};
  }
  VkCommandBufferAllocateInfo allocateInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  allocateInfo.commandPool = state.oneShotPool;
  allocateInfo.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  allocateInfo.commandBufferCount = 1;
  VkCommandBuffer commands = VK_NULL_HANDLE;
  PRISM_TRY(check(state.vk.vkAllocateCommandBuffers(state.device, &allocateInfo, &commands),
                  "vkAllocateCommandBuffers", label));
  struct FreeOnExit {
    vk::ContextState& state;
    VkCommandBuffer commands;
    ~FreeOnExit() { state.vk.vkFreeCommandBuffers(state.device, state.oneShotPool, 1, &commands); }
  } freeOnExit{state, commands};
  setName(state, commands, label);

  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  PRISM_TRY(check(state.vk.vkBeginCommandBuffer(commands, &begin), "vkBeginCommandBuffer", label));
  {
    DebugLabel scope(state, commands, label);
    record(commands);
  }
  PRISM_TRY(check(state.vk.vkEndCommandBuffer(commands), "vkEndCommandBuffer", label));

  VkFenceCreateInfo fenceInfo{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VkFence rawFence = VK_NULL_HANDLE;
  PRISM_TRY(check(state.vk.vkCreateFence(state.device, &fenceInfo, state.callbacks, &rawFence),
                  "vkCreateFence", label));
  Fence fence(state, rawFence);
  setName(state, rawFence, label);

  VkCommandBufferSubmitInfo commandInfo{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
  commandInfo.commandBuffer = commands;
  VkSubmitInfo2 submit{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
  submit.commandBufferInfoCount = 1;
  submit.pCommandBufferInfos = &commandInfo;
  PRISM_TRY(check(state.vk.vkQueueSubmit2(state.queue, 1, &submit, rawFence), "vkQueueSubmit2", label));
  return check(state.vk.vkWaitForFences(state.device, 1, &rawFence, VK_TRUE, UINT64_MAX), "vkWaitForFences",
               label);
}

VkImageMemoryBarrier2 makeImageBarrier(VkImage image, VkImageSubresourceRange range,
                                       const ResourceState& from, const ResourceState& to) {
  VkImageMemoryBarrier2 barrier{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
  barrier.srcStageMask = from.stage;
  barrier.srcAccessMask = from.access;
  barrier.dstStageMask = to.stage;
  barrier.dstAccessMask = to.access;
  barrier.oldLayout = from.layout;
  barrier.newLayout = to.layout;
  barrier.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  barrier.image = image;
  barrier.subresourceRange = range;
  return barrier;
}

void imageBarrier(vk::ContextState& state, VkCommandBuffer commands, VkImage image,
                  VkImageSubresourceRange range, const ResourceState& from, const ResourceState& to) {
  const VkImageMemoryBarrier2 barrier = makeImageBarrier(image, range, from, to);
  VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dependency.imageMemoryBarrierCount = 1;
  dependency.pImageMemoryBarriers = &barrier;
  state.vk.vkCmdPipelineBarrier2(commands, &dependency);
}

void memoryBarrier(vk::ContextState& state, VkCommandBuffer commands, VkPipelineStageFlags2 srcStage,
                   VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess) {
  VkMemoryBarrier2 barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
  barrier.srcStageMask = srcStage;
  barrier.srcAccessMask = srcAccess;
  barrier.dstStageMask = dstStage;
  barrier.dstAccessMask = dstAccess;
  VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dependency.memoryBarrierCount = 1;
  dependency.pMemoryBarriers = &barrier;
  state.vk.vkCmdPipelineBarrier2(commands, &dependency);
}

void transferToHostBarrier(vk::ContextState& state, VkCommandBuffer commands) {
  memoryBarrier(state, commands, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
}

Status recordImageUpload(vk::ContextState& state, VkCommandBuffer commands, const Image& image, uint32_t mip,
                         uint32_t layer, std::span<const std::byte> texels, const ResourceState& after,
                         std::vector<Buffer>& staging) {
  PRISM_TRY_ASSIGN(const VkDeviceSize bytes, subresourceBytes(image, mip, layer));
  if (texels.size() != bytes) {
    return Error{"uploadImage: " + std::to_string(texels.size()) + " bytes given, mip " +
                 std::to_string(mip) + " needs " + std::to_string(bytes)};
  }
  PRISM_TRY_ASSIGN(Buffer source,
                   createBuffer(state, {bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUsage::Upload},
                                "prism.upload_staging"));
  std::memcpy(source.mapped(), texels.data(), bytes);
  const VkImageSubresourceRange range{aspectOf(image.desc().format), mip, 1, layer, 1};
  const VkBufferImageCopy region = copyRegion(image, mip, layer);
  imageBarrier(state, commands, image.get(), range, ResourceState{}, kTransferDst);
  state.vk.vkCmdCopyBufferToImage(commands, source.get(), image.get(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                                  1, &region);
  imageBarrier(state, commands, image.get(), range, kTransferDst, after);
  staging.push_back(std::move(source));
  return {};
}

Status recordBufferUpload(vk::ContextState& state, VkCommandBuffer commands, const Buffer& buffer,
                          std::span<const std::byte> bytes, std::vector<Buffer>& staging) {
  if (bytes.size() > buffer.size()) {
    return Error{"uploadBuffer: " + std::to_string(bytes.size()) + " bytes into a buffer of " +
                 std::to_string(buffer.size())};
  }
  if (bytes.empty()) return {};
  PRISM_TRY_ASSIGN(Buffer source,
                   createBuffer(state, {bytes.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUsage::Upload},
                                "prism.upload_staging"));
  std::memcpy(source.mapped(), bytes.data(), bytes.size());
  const VkBufferCopy region{0, 0, bytes.size()};
  state.vk.vkCmdCopyBuffer(commands, source.get(), buffer.get(), 1, &region);
  memoryBarrier(state, commands, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_READ_BIT);
  staging.push_back(std::move(source));
  return {};
}

Status uploadImage(vk::ContextState& state, const Image& image, uint32_t mip, uint32_t layer,
                   std::span<const std::byte> texels, const ResourceState& after) {
  std::vector<Buffer> staging;
  Status recorded;
  PRISM_TRY(submitOneShot(state, "prism.upload_image", [&](VkCommandBuffer commands) {
    recorded = recordImageUpload(state, commands, image, mip, layer, texels, after, staging);
  }));
  return recorded;
}

Status uploadBuffer(vk::ContextState& state, const Buffer& buffer, std::span<const std::byte> bytes) {
  if (bytes.empty()) return {};
  std::vector<Buffer> staging;
  Status recorded;
  PRISM_TRY(submitOneShot(state, "prism.upload_buffer", [&](VkCommandBuffer commands) {
    recorded = recordBufferUpload(state, commands, buffer, bytes, staging);
  }));
  return recorded;
}

Result<std::vector<std::byte>> readImage(vk::ContextState& state, const Image& image, uint32_t mip,
                                         uint32_t layer, const ResourceState& current) {
  PRISM_TRY_ASSIGN(const VkDeviceSize bytes, subresourceBytes(image, mip, layer));
  PRISM_TRY_ASSIGN(Buffer staging,
                   createBuffer(state, {bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUsage::Readback},
                                "prism.readback_staging"));
  const VkImageSubresourceRange range{aspectOf(image.desc().format), mip, 1, layer, 1};
  const VkBufferImageCopy region = copyRegion(image, mip, layer);
  // Whatever uses the image next must wait for this copy's read (and see the layout
  // transition back): the image returns to its layout with a conservative scope.
  const ResourceState back{current.layout, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                           VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT};
  PRISM_TRY(submitOneShot(state, "prism.read_image", [&](VkCommandBuffer commands) {
    imageBarrier(state, commands, image.get(), range, current, kTransferSrc);
    state.vk.vkCmdCopyImageToBuffer(commands, image.get(), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                    staging.get(), 1, &region);
    transferToHostBarrier(state, commands);
    if (current.layout != VK_IMAGE_LAYOUT_UNDEFINED) {
      imageBarrier(state, commands, image.get(), range, kTransferSrc, back);
    }
  }));
  std::vector<std::byte> texels(bytes);
  std::memcpy(texels.data(), staging.mapped(), bytes);
  return texels;
}

}  // namespace prism::vk
