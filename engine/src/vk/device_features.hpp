// The device features Prism's passes use, each with why: checked against what a device
// offers (any context) and against what a host enabled on its device (createFromHost,
// from the chain the host gave vkCreateDevice: Vulkan cannot be asked afterwards).
#pragma once

#include <vulkan/vulkan.h>

#include <span>
#include <string>

#include "prism/context.hpp"
#include "vk/dispatch.hpp"

namespace prism::vk {

// The core feature structs, as one query reads them or one host chain holds them.
struct CoreFeatures {
  VkPhysicalDeviceFeatures core{};
  VkPhysicalDeviceVulkan11Features v11{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_1_FEATURES};
  VkPhysicalDeviceVulkan12Features v12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
  VkPhysicalDeviceVulkan13Features v13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
};

CoreFeatures supportedFeatures(const Dispatch& vk, VkPhysicalDevice physicalDevice);
// What a VkDeviceCreateInfo pNext chain (and its pEnabledFeatures) enabled: the core
// structs, VkPhysicalDeviceFeatures2, and the extension structs Vulkan 1.3 promoted.
CoreFeatures enabledFeatures(const void* chain, const VkPhysicalDeviceFeatures* enabled);

// The required features `features` lacks, one "name (why)" each, joined by "; "; empty
// when none is missing.
std::string missingFeatures(const CoreFeatures& features);

// The list DeviceRequirements::features() returns.
std::span<const DeviceRequirements::Feature> requiredFeatureList();

}  // namespace prism::vk
