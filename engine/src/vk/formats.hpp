// Facts about the VkFormats Prism uses.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>

namespace prism::vk {

// Bytes per texel of an uncompressed format; 0 for a format Prism does not handle.
uint32_t bytesPerTexel(VkFormat format);

}  // namespace prism::vk
