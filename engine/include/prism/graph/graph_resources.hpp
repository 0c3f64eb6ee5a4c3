// The physical side of frame graphs on one Context: transient memory heaps, the images
// and buffers placed in them, views, and persistent textures. Kept across frames, so
// rebuilding the same graph every frame creates no Vulkan objects after the first.
//
// Reuse assumes the previous execution with these resources has finished on the GPU
// (headless: its fence; a host: its frame fence) before the next one is recorded.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "prism/context.hpp"
#include "prism/graph/frame_graph.hpp"

namespace prism::graph {

struct PassTiming {
  std::string pass;
  double milliseconds;  // GPU time between the pass's first and last command
};

struct GraphResourceStats {
  uint64_t imagesCreated = 0;
  uint64_t imageViewsCreated = 0;
  uint64_t buffersCreated = 0;
  uint64_t heapsAllocated = 0;
};

class GraphResources final : public GraphDevice {
 public:
  explicit GraphResources(Context& context);
  ~GraphResources() override;
  GraphResources(const GraphResources&) = delete;
  GraphResources& operator=(const GraphResources&) = delete;

  VkMemoryRequirements imageRequirements(const TextureDesc& desc, VkImageUsageFlags usage) const override;
  VkMemoryRequirements bufferRequirements(const BufferDesc& desc, VkBufferUsageFlags usage) const override;
  VkFormatFeatureFlags formatFeatures(VkFormat format) const override;
  bool persistentExists(std::string_view name, const TextureDesc& desc) const override;

  // Cumulative counts of the Vulkan objects these resources have created.
  const GraphResourceStats& stats() const;
  // With timestamps on, every execute writes a GPU timestamp before and after each pass.
  void enableTimestamps(bool enabled);
  // The last execution's per-pass GPU times; call after its submission has finished.
  Result<std::vector<PassTiming>> passTimings() const;

  // A persistent texture's image, or VK_NULL_HANDLE before its first frame.
  VkImage persistentImage(std::string_view name) const;

  struct Impl;  // Prism-internal

 private:
  friend class FrameGraph;  // execute() binds the plan to these resources
  std::unique_ptr<Impl> impl_;
};

}  // namespace prism::graph
