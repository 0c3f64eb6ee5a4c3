// Every way a pass can touch a resource, the one table that maps each access to its
// synchronization2 stage, access mask and image layout, and the state a resource is
// left in. Nothing else in Prism spells stage or access masks. The frame graph speaks
// these as prism::graph::Access and prism::graph::ResourceState.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>

namespace prism {

enum class Access : uint8_t {
  // images
  SampledFragment,
  SampledCompute,
  SampledGraphics,  // any graphics shader stage (displacement samples in vertex and tessellation)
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

// Where a resource (or a subresource of an image) stands: its layout (images) and the
// last stage/access that used it. Host images enter Prism with one and leave with one.
struct ResourceState {
  VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
  VkPipelineStageFlags2 stage = VK_PIPELINE_STAGE_2_NONE;
  VkAccessFlags2 access = VK_ACCESS_2_NONE;
  friend bool operator==(const ResourceState&, const ResourceState&) = default;
};

// The state `access` leaves a resource in.
constexpr ResourceState stateAfter(const AccessInfo& info) { return {info.layout, info.stage, info.access}; }

}  // namespace prism
