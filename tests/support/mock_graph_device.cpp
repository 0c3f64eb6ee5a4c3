#include "mock_graph_device.hpp"

#include <algorithm>

#include "vk/formats.hpp"

namespace prism::test {

VkMemoryRequirements MockGraphDevice::imageRequirements(const graph::TextureDesc& desc,
                                                        VkImageUsageFlags) const {
  VkDeviceSize bytes = 0;
  for (uint32_t mip = 0; mip < desc.mipLevels; ++mip) {
    bytes += VkDeviceSize(std::max(1u, desc.width >> mip)) * std::max(1u, desc.height >> mip) *
             std::max(1u, desc.depth >> mip) * desc.layers * std::max(1u, vk::bytesPerTexel(desc.format));
  }
  return {(bytes + 255) & ~VkDeviceSize(255), 256, 0x1};
}

VkMemoryRequirements MockGraphDevice::bufferRequirements(const graph::BufferDesc& desc,
                                                         VkBufferUsageFlags) const {
  return {(desc.size + 63) & ~VkDeviceSize(63), 64, 0x1};
}

VkFormatFeatureFlags MockGraphDevice::formatFeatures(VkFormat format) const {
  VkFormatFeatureFlags all = VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT | VK_FORMAT_FEATURE_STORAGE_IMAGE_BIT |
                             VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT |
                             VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT |
                             VK_FORMAT_FEATURE_TRANSFER_SRC_BIT | VK_FORMAT_FEATURE_TRANSFER_DST_BIT;
  if (format == VK_FORMAT_R8G8B8A8_SRGB) all &= ~VK_FORMAT_FEATURE_STORAGE_IMAGE_BIT;
  return all;
}

}  // namespace prism::test
