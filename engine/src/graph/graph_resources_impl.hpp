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
  // Destroys what the frames up to `completed` retired.
  void collectRetired();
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
  // `frame` is being recorded; `completed` is the newest frame finished on the GPU.
  // Headless (no beginFrame): each execute is a frame and its predecessor has finished.
  bool hostFrames = false;
  uint64_t frame = 0;
  uint64_t completed = 0;
  std::vector<Heap> heaps;
  std::map<ImageKey, ImageEntry> images;
  std::map<BufferKey, BufferEntry> buffers;
  std::map<std::string, PersistentEntry, std::less<>> persistent;
  // Views of host images, by image and view; dropped when unused for a few frames.
  struct ImportedView {
    vk::ImageView view;
    uint64_t lastFrame = 0;
  };
  using ImportedViewKey = std::tuple<VkImage, VkFormat, ViewKey>;
  std::map<ImportedViewKey, ImportedView> importedViews;

  // What a frame in flight may still use, with the frame that last used it: destroyed in
  // order once that frame completes.
  struct Retired {
    virtual ~Retired() = default;
  };
  std::vector<std::pair<uint64_t, std::unique_ptr<Retired>>> retired;
  template <typename T>
  void retire(T object, uint64_t lastUse) {
    struct Kept final : Retired {
      explicit Kept(T kept) : value(std::move(kept)) {}
      T value;
    };
    retired.emplace_back(lastUse, std::make_unique<Kept>(std::move(object)));
  }
  void retireHeapMemory(const vk::MemoryAllocation& memory, uint64_t lastUse);

  // Timestamps: two queries per pass, one pool per frame that may still be running.
  bool timestamps = false;
  struct TimedFrame {
    uint64_t frame = 0;
    vk::Owned<VkQueryPool> pool;
    uint32_t capacity = 0;
    std::vector<std::string> passes;
  };
  std::vector<TimedFrame> timedFrames;
  // A pool for this execution's `passes`: one no running frame still writes.
  Result<TimedFrame*> prepareQueries(uint32_t passes);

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
