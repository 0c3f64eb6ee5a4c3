// The physical side of frame graphs on one Context: transient memory heaps, the images
// and buffers placed in them, views, and persistent textures. Kept across frames, so
// rebuilding the same graph every frame creates no Vulkan objects after the first.
//
// Frames in flight: a host that records frame N+1 while frames N and N-1 run calls
// beginFrame(N + 1, newest completed frame) before recording it. Nothing a frame newer
// than the completed one may still use is then destroyed, reset or overwritten: views,
// outgrown heaps, evicted or recreated images and buffers, and timestamp queries wait for
// their frame to complete, and the first use of each transient in a frame waits for the
// earlier frames' work on its memory (one barrier, see GraphDevice::framesOverlap).
// Without beginFrame every execute counts as a frame whose predecessor has finished on
// the GPU (headless tools wait for each one).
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
  bool framesOverlap() const override;

  // `frame` numbers the host's frames (1, 2, 3, ...: one more each frame, several graphs
  // may execute in one); `completedFrame` is the newest frame whose GPU work has finished
  // (a fence or timeline semaphore value; 0 for none), never `frame` or newer. Objects
  // retired by completed frames are destroyed here.
  Status beginFrame(uint64_t frame, uint64_t completedFrame);
  // After beginFrame, views of imported images are kept across frames, found by VkImage:
  // call this before destroying an image a graph imported (its views go once the frames
  // that used them complete).
  void forgetImage(VkImage image);

  // Cumulative counts of the Vulkan objects these resources have created.
  const GraphResourceStats& stats() const;
  // With timestamps on, every execute writes a GPU timestamp before and after each pass.
  void enableTimestamps(bool enabled);
  // Per-pass GPU times: of the newest completed frame that recorded them (after
  // beginFrame), or of the last execution (without: call after its submission finished).
  Result<std::vector<PassTiming>> passTimings() const;

  // A persistent texture's image, or VK_NULL_HANDLE before its first frame.
  VkImage persistentImage(std::string_view name) const;

  struct Impl;  // Prism-internal

 private:
  friend class FrameGraph;  // execute() binds the plan to these resources
  std::unique_ptr<Impl> impl_;
};

}  // namespace prism::graph
