// What FrameGraph::compile produces: plain data (no Vulkan objects), so tests check
// culling, lifetimes, memory aliasing and every barrier without a GPU.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <string>
#include <vector>

#include "prism/graph/resources.hpp"

namespace prism::graph {

// One image barrier over a block of subresources (mips x layers).
struct ImageBarrierPlan {
  uint32_t resource = kInvalidIndex;
  uint32_t baseMip = 0, mipCount = 0, baseLayer = 0, layerCount = 0;
  VkPipelineStageFlags2 srcStage = 0, dstStage = 0;
  VkAccessFlags2 srcAccess = 0, dstAccess = 0;
  VkImageLayout oldLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  VkImageLayout newLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  friend bool operator==(const ImageBarrierPlan&, const ImageBarrierPlan&) = default;
};

struct BufferBarrierPlan {
  uint32_t resource = kInvalidIndex;
  VkPipelineStageFlags2 srcStage = 0, dstStage = 0;
  VkAccessFlags2 srcAccess = 0, dstAccess = 0;
  friend bool operator==(const BufferBarrierPlan&, const BufferBarrierPlan&) = default;
};

// Dynamic-rendering attachment of a graphics pass, with load/store derived by the graph.
struct AttachmentPlan {
  uint32_t resource = kInvalidIndex;
  Subresource range;  // resolved: one mip, a layer range
  bool depth = false;
  uint32_t resolveSource = kInvalidIndex;  // a resolve target: the multisampled attachment's resource
  VkAttachmentLoadOp load = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  VkAttachmentStoreOp store = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  VkClearValue clear{};
};

// A range [first, first + count) into one of CompiledGraph's flat arrays.
struct Span {
  uint32_t first = 0;
  uint32_t count = 0;
};

struct PassPlan {
  uint32_t pass = kInvalidIndex;  // declaration index
  Span imageBarriers;             // recorded before the pass, in one vkCmdPipelineBarrier2
  Span bufferBarriers;
  Span attachments;       // non-empty: the graph begins dynamic rendering around it
  uint32_t viewMask = 0;  // multiview rendering when non-zero
};

enum class ResourceKind { Transient, Imported, Persistent };

struct ResourcePlan {
  ResourceKind kind = ResourceKind::Transient;
  bool texture = true;
  bool culled = true;                  // no surviving pass uses it
  uint32_t firstPass = kInvalidIndex;  // lifetime, as indices into CompiledGraph::passes
  uint32_t lastPass = kInvalidIndex;
  VkImageUsageFlags imageUsage = 0;  // union of every surviving use
  VkBufferUsageFlags bufferUsage = 0;
  uint32_t heap = kInvalidIndex;  // transients: where their memory lives
  VkDeviceSize offset = 0;
  VkDeviceSize size = 0;
};

struct HeapPlan {
  VkDeviceSize size = 0;
  VkDeviceSize alignment = 1;
  uint32_t memoryTypeBits = 0;
  bool images = true;  // images and buffers never share a heap (bufferImageGranularity)
};

struct CompiledGraph {
  std::vector<PassPlan> passes;         // surviving passes, in execution order
  std::vector<uint32_t> culledPasses;   // declaration indices
  std::vector<ResourcePlan> resources;  // indexed like the graph's resources
  std::vector<ImageBarrierPlan> imageBarriers;
  std::vector<BufferBarrierPlan> bufferBarriers;
  std::vector<AttachmentPlan> attachments;
  PassPlan exit;  // barriers after the last pass: imported/persistent exit states
  std::vector<HeapPlan> heaps;
  VkDeviceSize peakTransientBytes = 0;       // sum of heap sizes (with aliasing)
  VkDeviceSize unaliasedTransientBytes = 0;  // what the transients would need without it
};

}  // namespace prism::graph
