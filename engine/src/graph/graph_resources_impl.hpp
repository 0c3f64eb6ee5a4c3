// GraphResources' internals, shared with the executor.
#pragma once

#include <map>
#include <string>
#include <tuple>
#include <vector>

#include "graph/graph_state.hpp"
#include "prism/graph/graph_resources.hpp"
#include "vk/context_state.hpp"
#include "vk/resources.hpp"

namespace prism::graph {

vk::ImageDesc toImageDesc(const TextureDesc& desc, VkImageUsageFlags usage);

struct GraphResources::Impl {
  explicit Impl(Context& context) : state(vk::stateOf(context)) {}
  ~Impl();

  // Binds a physical image or buffer to every surviving resource of `graph`'s plan.
  Status prepare(const detail::GraphState& graph);
  // A view of `range` of resource `r` (resolved range), created once and cached.
  Result<VkImageView> view(const detail::GraphState& graph, uint32_t r, Subresource range,
                           VkImageViewType type);
  // Persistent textures written this frame exist from now on.
  void finishFrame(const detail::GraphState& graph);

  struct ViewKey {
    Subresource range;
    VkImageViewType type;
    bool operator<(const ViewKey& other) const {
      return std::tie(range.baseMip, range.mipCount, range.baseLayer, range.layerCount, type) <
             std::tie(other.range.baseMip, other.range.mipCount, other.range.baseLayer,
                      other.range.layerCount, other.type);
    }
  };
  struct ImageEntry {
    vk::Image image;  // bound to a heap (transient) or with its own memory (persistent)
    std::map<ViewKey, vk::ImageView> views;
    VkImageUsageFlags usage = 0;
    uint64_t lastFrame = 0;
  };
  struct Heap {
    vk::MemoryAllocation memory;
    HeapPlan plan;
  };
  // What identifies a transient's physical image: where it lives and what it is.
  using ImageKey = std::tuple<uint32_t, VkDeviceSize, uint32_t, VkFormat, uint32_t, uint32_t, uint32_t,
                              uint32_t, uint32_t, VkImageUsageFlags>;
  using BufferKey = std::tuple<uint32_t, VkDeviceSize, VkDeviceSize, VkBufferUsageFlags>;
  struct BufferEntry {
    vk::Buffer buffer;
    uint64_t lastFrame = 0;
  };
  struct PersistentEntry {
    TextureDesc desc;
    ImageEntry entry;
    bool initialized = false;  // written by a finished frame
  };

  vk::ContextState& state;
  GraphResourceStats stats;
  uint64_t frame = 0;
  std::vector<Heap> heaps;
  std::map<ImageKey, ImageEntry> images;
  std::map<BufferKey, BufferEntry> buffers;
  std::map<std::string, PersistentEntry, std::less<>> persistent;
  std::vector<vk::ImageView> importedViews;  // per frame: host images may go away

  // Timestamps: two queries per pass of the last execution.
  bool timestamps = false;
  vk::Owned<VkQueryPool> queryPool;
  uint32_t queryCapacity = 0;
  std::vector<std::string> timedPasses;
  Status prepareQueries(uint32_t passes);

  // This frame's physical resources, per graph resource index.
  std::vector<VkImage> frameImages;
  std::vector<VkBuffer> frameBuffers;
  std::vector<ImageEntry*> frameEntries;  // null for imported images

 private:
  Status prepareHeaps(const CompiledGraph& plan);
  Result<ImageEntry*> transientImage(const detail::ResourceRecord& record, const ResourcePlan& plan);
  Result<ImageEntry*> persistentImage(const detail::ResourceRecord& record);
  Result<VkBuffer> transientBuffer(const detail::ResourceRecord& record, const ResourcePlan& plan);
};

}  // namespace prism::graph
