// Facts about the VkFormats Prism uses.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <string>

namespace prism::vk {

// Bytes per texel of an uncompressed format; 0 for a format Prism does not handle.
uint32_t bytesPerTexel(VkFormat format);

// The format's name without its VK_FORMAT_ prefix (a host's usual colour, depth and float
// formats), or "VkFormat <number>" for others: for error messages.
std::string formatName(VkFormat format);

}  // namespace prism::vk
