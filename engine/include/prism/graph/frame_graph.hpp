// prism::graph::FrameGraph: declare passes and the resources they use, compile (cull,
// lifetimes, memory aliasing, per-subresource barriers), execute into a command
// buffer. Rebuilt every frame; compile costs microseconds.
//
//   FrameGraph graph;
//   struct Fill { Texture target; };
//   graph.addPass<Fill>("fill",
//       [](Builder& b, Fill& d) {
//         d.target = b.create("target", TextureDesc::image2D(VK_FORMAT_R32G32B32A32_UINT, 64, 64));
//         d.target = b.write(d.target, Access::StorageWriteCompute);
//       },
//       [](const Fill& d, PassContext& pass) { /* bind, dispatch on pass.commands() */ });
//   auto compiled = graph.compile(resources);      // errors name pass, resource, file:line
//   auto status = graph.execute(resources, commandBuffer);
#pragma once

#include <functional>
#include <memory>
#include <source_location>
#include <string>
#include <string_view>

#include "prism/graph/plan.hpp"
#include "prism/graph/resources.hpp"
#include "prism/result.hpp"

namespace prism::graph {

class FrameGraph;
class GraphResources;

// What compile needs to know of the device. GraphResources answers from a Context;
// tests answer with a mock, so plans are checked without a GPU.
class GraphDevice {
 public:
  virtual ~GraphDevice() = default;
  virtual VkMemoryRequirements imageRequirements(const TextureDesc& desc, VkImageUsageFlags usage) const = 0;
  virtual VkMemoryRequirements bufferRequirements(const BufferDesc& desc, VkBufferUsageFlags usage) const = 0;
  virtual VkFormatFeatureFlags formatFeatures(VkFormat format) const = 0;
  // Whether a persistent texture of this name and description survives from an earlier
  // frame (its content is then defined and in the persistent rest state).
  virtual bool persistentExists(std::string_view name, const TextureDesc& desc) const = 0;
  // Whether an earlier frame's graph may still run on the GPU while this one does (frames
  // in flight): the first use of each transient then waits for it.
  virtual bool framesOverlap() const { return false; }
};

// Handed to a pass's execute function: the command buffer and the physical resources.
class PassContext {
 public:
  virtual ~PassContext() = default;
  virtual VkCommandBuffer commands() const = 0;
  virtual VkImage image(Texture texture) const = 0;
  // A view of `range` (default: the whole texture); cached by the graph's resources.
  virtual VkImageView view(Texture texture, Subresource range = {},
                           VkImageViewType type = VK_IMAGE_VIEW_TYPE_MAX_ENUM) const = 0;
  virtual VkBuffer buffer(Buffer buffer) const = 0;
  virtual const TextureDesc& desc(Texture texture) const = 0;
};

namespace detail {
struct PassNodeBase {
  virtual ~PassNodeBase() = default;
  virtual void execute(PassContext& context) const = 0;
};
template <typename Data>
struct PassNode final : PassNodeBase {
  Data data{};
  std::function<void(const Data&, PassContext&)> run;
  void execute(PassContext& context) const override { run(data, context); }
};
struct GraphState;
}  // namespace detail

// Declares what one pass creates, reads and writes. Every call records where it was
// made, so errors point at the declaring line.
class Builder {
 public:
  using Location = std::source_location;

  Texture create(std::string_view name, const TextureDesc& desc, Location at = Location::current());
  Buffer create(std::string_view name, const BufferDesc& desc, Location at = Location::current());
  // Host resources, as FrameGraph::importTexture/importBuffer (for passes that bring
  // their own inputs).
  Texture importTexture(std::string_view name, const ImportedTexture& texture,
                        Location at = Location::current());
  Buffer importBuffer(std::string_view name, const ImportedBuffer& buffer, Location at = Location::current());

  // A texture kept across frames by name ("history"); never aliased.
  Texture persistent(std::string_view name, const TextureDesc& desc, Location at = Location::current());

  Texture read(Texture texture, Access access, Subresource range = {}, Location at = Location::current());
  [[nodiscard]] Texture write(Texture texture, Access access, Subresource range = {},
                              Location at = Location::current());
  Buffer read(Buffer buffer, Access access, Location at = Location::current());
  [[nodiscard]] Buffer write(Buffer buffer, Access access, Location at = Location::current());

  // Attachments make the pass a graphics pass: the graph begins dynamic rendering
  // around its execute function, with load/store ops derived from use.
  [[nodiscard]] Texture colorAttachment(Texture texture, ColorAttachment attachment = {},
                                        Subresource range = Subresource::mip(0),
                                        Location at = Location::current());
  [[nodiscard]] Texture depthAttachment(Texture texture, DepthAttachment attachment = {},
                                        Subresource range = Subresource::mip(0),
                                        Location at = Location::current());

  // At the end of the pass the multisampled colour attachment `multisampled` (declared
  // first, in this pass) is averaged into `target` (single-sampled, same format and size).
  [[nodiscard]] Texture resolveAttachment(Texture multisampled, Texture target,
                                          Location at = Location::current());

  // The pass has effects outside the graph: never culled.
  void sideEffect();
  // Renders with multiview: view i goes to layer i of each attachment (bits of viewMask).
  void multiview(uint32_t viewMask);
  // The pass cannot be recorded as asked (bad settings, say): compile() fails with this
  // problem, naming the pass and the line that called fail().
  void fail(std::string_view problem, Location at = Location::current());

 private:
  friend class FrameGraph;
  Builder(detail::GraphState& graph, uint32_t pass) : graph_(graph), pass_(pass) {}
  bool accessMatches(Access access, bool write, const Location& at);
  Texture attachment(Texture texture, bool depth, AttachmentLoad load, VkClearValue clear, Subresource range,
                     const Location& at);
  detail::GraphState& graph_;
  uint32_t pass_;
};

class FrameGraph {
 public:
  FrameGraph();
  ~FrameGraph();
  FrameGraph(FrameGraph&&) noexcept;
  FrameGraph& operator=(FrameGraph&&) noexcept;

  // Declares a pass: `setup(Builder&, Data&)` runs now; `execute(const Data&,
  // PassContext&)` runs at execute time if the pass survives culling. Returns the data
  // setup filled in (its handles are what later passes use); it stays valid as long as
  // the graph.
  template <typename Data, typename Setup, typename Execute>
  const Data& addPass(std::string_view name, Setup&& setup, Execute&& execute,
                      std::source_location at = std::source_location::current()) {
    auto node = std::make_unique<detail::PassNode<Data>>();
    node->run = std::forward<Execute>(execute);
    Data& data = node->data;
    Builder builder = beginPass(name, std::move(node), at);
    setup(builder, data);
    return data;
  }

  Texture importTexture(std::string_view name, const ImportedTexture& texture,
                        std::source_location at = std::source_location::current());
  Buffer importBuffer(std::string_view name, const ImportedBuffer& buffer,
                      std::source_location at = std::source_location::current());
  // A transient resource outside any pass (as Builder::create), for code that hands a
  // target to the pass that writes it.
  Texture create(std::string_view name, const TextureDesc& desc,
                 std::source_location at = std::source_location::current());
  Buffer create(std::string_view name, const BufferDesc& desc,
                std::source_location at = std::source_location::current());
  // A persistent texture outside any pass (as Builder::persistent).
  Texture persistent(std::string_view name, const TextureDesc& desc,
                     std::source_location at = std::source_location::current());

  // Validates, culls, places memory and plans barriers. Every declaration error found
  // is in the message, each naming pass, resource and source location.
  Status compile(const GraphDevice& device);
  const CompiledGraph& compiled() const;

  // Records every surviving pass into `commands` (outside any render pass): barriers,
  // debug labels, dynamic rendering. Needs a successful compile.
  Status execute(GraphResources& resources, VkCommandBuffer commands);

  // Graphviz DOT of the compiled graph: passes, resource versions, culled nodes grey,
  // barriers on the edges that need them.
  std::string toDot() const;

  // Forgets every pass and resource (keeps allocated capacity) for the next frame.
  void reset();
  // The names of the passes declared from now on start with `prefix` (empty: none), so
  // the work one caller adds through shared passes is told apart in timings and labels
  // ("probe3.face2/capture.face2"). reset() clears it.
  void setPassPrefix(std::string_view prefix);

  uint32_t passCount() const;
  uint32_t resourceCount() const;
  std::string_view passName(uint32_t pass) const;
  std::string_view resourceName(uint32_t resource) const;
  // What a texture handle was declared with (a default description for a bad handle).
  TextureDesc textureDesc(Texture texture) const;
  // The resource a handle is a version of.
  uint32_t resourceOf(Texture texture) const;
  uint32_t resourceOf(Buffer buffer) const;

 private:
  Builder beginPass(std::string_view name, std::unique_ptr<detail::PassNodeBase> node,
                    std::source_location at);
  std::unique_ptr<detail::GraphState> state_;
};

}  // namespace prism::graph
