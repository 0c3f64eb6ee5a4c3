// Every way a pass can touch a resource, and the one table that maps each access to
// its synchronization2 stage, access mask and image layout. Nothing else in Prism
// spells stage or access masks for graph resources.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>

namespace prism::graph {

enum class Access : uint8_t {
  // images
  SampledFragment,
  SampledCompute,
  StorageReadCompute,
  StorageWriteCompute,
  StorageReadWriteCompute,
  StorageReadFragment,
  ColorAttachmentWrite,
  DepthAttachmentWrite,
  DepthAttachmentRead,
  // images or buffers
  TransferSrc,
  TransferDst,
  // buffers
  VertexBuffer,
  IndexBuffer,
  IndirectBuffer,
  UniformCompute,
  UniformGraphics,
  StorageBufferReadCompute,
  StorageBufferWriteCompute,
  StorageBufferReadWriteCompute,
  StorageBufferReadGraphics,
  Count
};

struct AccessInfo {
  const char* name;
  VkPipelineStageFlags2 stage;
  VkAccessFlags2 access;
  VkImageLayout layout;  // UNDEFINED for buffer-only accesses
  bool writes;
  bool forImages;
  bool forBuffers;
  VkImageUsageFlags imageUsage;        // what the image must be created with
  VkBufferUsageFlags bufferUsage;      // what the buffer must be created with
  VkFormatFeatureFlags formatFeature;  // what the image format must support (optimal tiling)
};

const AccessInfo& accessInfo(Access access);

}  // namespace prism::graph
