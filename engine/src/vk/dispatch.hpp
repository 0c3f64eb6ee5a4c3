// One Vulkan dispatch table per Context: every call Prism makes goes through it, so
// Prism uses exactly the instance and device it was given (no loader globals).
#pragma once

#include <vulkan/vulkan.h>

#include "prism/result.hpp"

namespace prism::vk {

#define PRISM_VK_LOADER_FUNCTIONS(X)    \
  X(vkCreateInstance)                   \
  X(vkEnumerateInstanceLayerProperties) \
  X(vkEnumerateInstanceExtensionProperties)

#define PRISM_VK_INSTANCE_FUNCTIONS(X)        \
  X(vkDestroyInstance)                        \
  X(vkEnumeratePhysicalDevices)               \
  X(vkGetPhysicalDeviceProperties)            \
  X(vkGetPhysicalDeviceProperties2)           \
  X(vkGetPhysicalDeviceFeatures2)             \
  X(vkGetPhysicalDeviceMemoryProperties)      \
  X(vkGetPhysicalDeviceQueueFamilyProperties) \
  X(vkGetPhysicalDeviceFormatProperties)      \
  X(vkEnumerateDeviceExtensionProperties)     \
  X(vkCreateDevice)                           \
  X(vkGetDeviceProcAddr)

// Instance-extension functions: null when VK_EXT_debug_utils is not enabled.
#define PRISM_VK_DEBUG_UTILS_FUNCTIONS(X) \
  X(vkCreateDebugUtilsMessengerEXT)       \
  X(vkDestroyDebugUtilsMessengerEXT)      \
  X(vkSetDebugUtilsObjectNameEXT)         \
  X(vkCmdBeginDebugUtilsLabelEXT)         \
  X(vkCmdEndDebugUtilsLabelEXT)

#define PRISM_VK_DEVICE_FUNCTIONS(X)     \
  X(vkDestroyDevice)                     \
  X(vkGetDeviceQueue)                    \
  X(vkDeviceWaitIdle)                    \
  X(vkQueueSubmit2)                      \
  X(vkQueueWaitIdle)                     \
  X(vkAllocateMemory)                    \
  X(vkFreeMemory)                        \
  X(vkMapMemory)                         \
  X(vkUnmapMemory)                       \
  X(vkCreateBuffer)                      \
  X(vkDestroyBuffer)                     \
  X(vkGetBufferMemoryRequirements)       \
  X(vkBindBufferMemory)                  \
  X(vkCreateImage)                       \
  X(vkDestroyImage)                      \
  X(vkGetImageMemoryRequirements)        \
  X(vkGetDeviceImageMemoryRequirements)  \
  X(vkGetDeviceBufferMemoryRequirements) \
  X(vkBindImageMemory)                   \
  X(vkCreateImageView)                   \
  X(vkDestroyImageView)                  \
  X(vkCreateSampler)                     \
  X(vkDestroySampler)                    \
  X(vkCreateShaderModule)                \
  X(vkDestroyShaderModule)               \
  X(vkCreateDescriptorSetLayout)         \
  X(vkDestroyDescriptorSetLayout)        \
  X(vkCreateDescriptorPool)              \
  X(vkDestroyDescriptorPool)             \
  X(vkAllocateDescriptorSets)            \
  X(vkUpdateDescriptorSets)              \
  X(vkCreatePipelineLayout)              \
  X(vkDestroyPipelineLayout)             \
  X(vkCreateComputePipelines)            \
  X(vkCreateGraphicsPipelines)           \
  X(vkDestroyPipeline)                   \
  X(vkCreateCommandPool)                 \
  X(vkDestroyCommandPool)                \
  X(vkResetCommandPool)                  \
  X(vkAllocateCommandBuffers)            \
  X(vkFreeCommandBuffers)                \
  X(vkBeginCommandBuffer)                \
  X(vkEndCommandBuffer)                  \
  X(vkCreateFence)                       \
  X(vkDestroyFence)                      \
  X(vkWaitForFences)                     \
  X(vkCreateQueryPool)                   \
  X(vkDestroyQueryPool)                  \
  X(vkGetQueryPoolResults)               \
  X(vkCmdResetQueryPool)                 \
  X(vkCmdWriteTimestamp2)                \
  X(vkCmdPipelineBarrier2)               \
  X(vkCmdCopyBuffer)                     \
  X(vkCmdUpdateBuffer)                   \
  X(vkCmdCopyBufferToImage)              \
  X(vkCmdCopyImage)                      \
  X(vkCmdCopyImageToBuffer)              \
  X(vkCmdBlitImage)                      \
  X(vkCmdClearColorImage)                \
  X(vkCmdFillBuffer)                     \
  X(vkCmdBindPipeline)                   \
  X(vkCmdBindDescriptorSets)             \
  X(vkCmdBindVertexBuffers)              \
  X(vkCmdBindIndexBuffer)                \
  X(vkCmdPushConstants)                  \
  X(vkCmdDispatch)                       \
  X(vkCmdBeginRendering)                 \
  X(vkCmdEndRendering)                   \
  X(vkCmdSetViewport)                    \
  X(vkCmdSetCullMode)                    \
  X(vkCmdSetScissor)                     \
  X(vkCmdDraw)                           \
  X(vkCmdDrawIndexed)                    \
  X(vkCmdPushDescriptorSetKHR)

#define PRISM_VK_DECLARE(name) PFN_##name name = nullptr;

struct Dispatch {
  PFN_vkGetInstanceProcAddr vkGetInstanceProcAddr = nullptr;
  PRISM_VK_LOADER_FUNCTIONS(PRISM_VK_DECLARE)
  PRISM_VK_INSTANCE_FUNCTIONS(PRISM_VK_DECLARE)
  PRISM_VK_DEBUG_UTILS_FUNCTIONS(PRISM_VK_DECLARE)
  PRISM_VK_DEVICE_FUNCTIONS(PRISM_VK_DECLARE)

  // Each stage fails naming the first entry point the driver did not return.
  Status loadLoader(PFN_vkGetInstanceProcAddr getInstanceProcAddr);
  Status loadInstance(VkInstance instance, bool debugUtils);
  Status loadDevice(VkDevice device);
};

#undef PRISM_VK_DECLARE

}  // namespace prism::vk
