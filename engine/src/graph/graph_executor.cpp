// FrameGraph::execute: records the compiled plan into a command buffer.
#include <vector>

#include "graph/graph_resources_impl.hpp"
#include "prism/try.hpp"
#include "vk/commands.hpp"
#include "vk/debug_names.hpp"

namespace prism::graph {
namespace {

using detail::GraphState;

class ExecutionContext final : public PassContext {
 public:
  ExecutionContext(const GraphState& graph, GraphResources::Impl& resources, VkCommandBuffer commands)
      : graph_(graph), resources_(resources), commands_(commands) {}

  VkCommandBuffer commands() const override { return commands_; }
  VkImage image(Texture texture) const override {
    const uint32_t r = resourceOf(texture.node, true);
    return r == kInvalidIndex ? VK_NULL_HANDLE : resources_.frameImages[r];
  }
  VkBuffer buffer(Buffer buffer) const override {
    const uint32_t r = resourceOf(buffer.node, false);
    return r == kInvalidIndex ? VK_NULL_HANDLE : resources_.frameBuffers[r];
  }
  const TextureDesc& desc(Texture texture) const override {
    const uint32_t r = resourceOf(texture.node, true);
    return r == kInvalidIndex ? invalidDesc_ : graph_.resources[r].textureDesc;
  }
  VkImageView view(Texture texture, Subresource range, VkImageViewType type) const override {
    const uint32_t r = resourceOf(texture.node, true);
    if (r == kInvalidIndex) return VK_NULL_HANDLE;
    auto view = resources_.view(graph_, r, range, type);
    if (!view) {
      fail(view.error().message);
      return VK_NULL_HANDLE;
    }
    return *view;
  }

  // The pass whose execute function runs next: it may resolve only what it declared.
  void beginPass(const detail::PassRecord& pass) { pass_ = &pass; }
  // A pass's execute function cannot return errors; the first one is reported after it.
  const std::string& firstError() const { return firstError_; }

 private:
  // The resource behind a handle this frame, or kInvalidIndex (and an error).
  uint32_t resourceOf(uint32_t node, bool texture) const {
    if (node >= graph_.nodes.size()) {
      fail("invalid handle");
      return kInvalidIndex;
    }
    const uint32_t r = graph_.nodes[node].resource;
    if (!declared(r)) {
      // Without a declaration the graph planned no barrier for this use.
      fail("resource '" + graph_.resources[r].name +
           "' was not declared by this pass (read or write it in setup)");
      return kInvalidIndex;
    }
    if (graph_.resources[r].texture != texture) {
      fail("resource '" + graph_.resources[r].name + "' is not a " + (texture ? "texture" : "buffer"));
      return kInvalidIndex;
    }
    if (texture ? resources_.frameImages[r] == VK_NULL_HANDLE
                : resources_.frameBuffers[r] == VK_NULL_HANDLE) {
      fail("resource '" + graph_.resources[r].name + "' is not used by any pass that survived culling");
      return kInvalidIndex;
    }
    return r;
  }
  bool declared(uint32_t resource) const {
    for (uint32_t a = pass_->firstAccess; a < pass_->firstAccess + pass_->accessCount; ++a) {
      if (graph_.accesses[a].resource == resource) return true;
    }
    return false;
  }
  void fail(const std::string& message) const {
    if (firstError_.empty()) firstError_ = message;
  }

  const GraphState& graph_;
  GraphResources::Impl& resources_;
  VkCommandBuffer commands_;
  const detail::PassRecord* pass_ = nullptr;
  mutable std::string firstError_;
  TextureDesc invalidDesc_{};
};

void recordBarriers(vk::ContextState& state, const GraphState& graph, const GraphResources::Impl& resources,
                    const PassPlan& pass, VkCommandBuffer commands,
                    std::vector<VkImageMemoryBarrier2>& images,
                    std::vector<VkBufferMemoryBarrier2>& buffers) {
  const CompiledGraph& plan = graph.compiled;
  images.clear();
  buffers.clear();
  for (uint32_t i = pass.imageBarriers.first; i < pass.imageBarriers.first + pass.imageBarriers.count; ++i) {
    const ImageBarrierPlan& b = plan.imageBarriers[i];
    const VkImageSubresourceRange range{vk::aspectOf(graph.resources[b.resource].textureDesc.format),
                                        b.baseMip, b.mipCount, b.baseLayer, b.layerCount};
    const VkImageMemoryBarrier2 barrier =
        vk::makeImageBarrier(resources.frameImages[b.resource], range, {b.oldLayout, b.srcStage, b.srcAccess},
                             {b.newLayout, b.dstStage, b.dstAccess});
    images.push_back(barrier);
  }
  for (uint32_t i = pass.bufferBarriers.first; i < pass.bufferBarriers.first + pass.bufferBarriers.count;
       ++i) {
    const BufferBarrierPlan& b = plan.bufferBarriers[i];
    VkBufferMemoryBarrier2 barrier{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2};
    barrier.srcStageMask = b.srcStage;
    barrier.srcAccessMask = b.srcAccess;
    barrier.dstStageMask = b.dstStage;
    barrier.dstAccessMask = b.dstAccess;
    barrier.srcQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    barrier.buffer = resources.frameBuffers[b.resource];
    barrier.size = VK_WHOLE_SIZE;
    buffers.push_back(barrier);
  }
  if (images.empty() && buffers.empty()) return;
  VkDependencyInfo dependency{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dependency.imageMemoryBarrierCount = uint32_t(images.size());
  dependency.pImageMemoryBarriers = images.data();
  dependency.bufferMemoryBarrierCount = uint32_t(buffers.size());
  dependency.pBufferMemoryBarriers = buffers.data();
  state.vk.vkCmdPipelineBarrier2(commands, &dependency);
}

VkImageViewType attachmentViewType(const Subresource& range) {
  return range.layerCount > 1 ? VK_IMAGE_VIEW_TYPE_2D_ARRAY : VK_IMAGE_VIEW_TYPE_2D;
}

// Every view the surviving passes declared (what they sample, store to and render to),
// made before any command is recorded: a view that cannot be made is an error naming its
// pass and resource, never a null handle in the middle of a pass.
Status createDeclaredViews(const GraphState& graph, GraphResources::Impl& resources) {
  constexpr VkImageUsageFlags kViewUsages = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT;
  const CompiledGraph& plan = graph.compiled;
  for (const PassPlan& pass : plan.passes) {
    const detail::PassRecord& record = graph.passes[pass.pass];
    auto made = [&](uint32_t resource, Subresource range, VkImageViewType type) -> Status {
      auto view = resources.view(graph, resource, range, type);
      if (view) return {};
      return Error{"pass '" + record.name + "': view of '" + graph.resources[resource].name +
                   "': " + view.error().message};
    };
    for (uint32_t i = pass.attachments.first; i < pass.attachments.first + pass.attachments.count; ++i) {
      const AttachmentPlan& a = plan.attachments[i];
      PRISM_TRY(made(a.resource, a.range, attachmentViewType(a.range)));
    }
    for (uint32_t a = record.firstAccess; a < record.firstAccess + record.accessCount; ++a) {
      const detail::AccessRecord& access = graph.accesses[a];
      if (!graph.resources[access.resource].texture || access.attachment != detail::AttachmentKind::None ||
          (accessInfo(access.access).imageUsage & kViewUsages) == 0)
        continue;
      PRISM_TRY(made(access.resource, access.range, VK_IMAGE_VIEW_TYPE_MAX_ENUM));
    }
  }
  return {};
}

Status beginRendering(vk::ContextState& state, const GraphState& graph, GraphResources::Impl& resources,
                      const PassPlan& pass, VkCommandBuffer commands) {
  const CompiledGraph& plan = graph.compiled;
  std::vector<VkRenderingAttachmentInfo> colors;
  std::vector<uint32_t> colorResources;
  std::vector<std::pair<uint32_t, VkImageView>> resolves;  // multisampled resource, target view
  VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  bool hasDepth = false;
  VkExtent2D extent{~0u, ~0u};
  uint32_t layers = 1;
  for (uint32_t i = pass.attachments.first; i < pass.attachments.first + pass.attachments.count; ++i) {
    const AttachmentPlan& a = plan.attachments[i];
    const TextureDesc& desc = graph.resources[a.resource].textureDesc;
    PRISM_TRY_ASSIGN(const VkImageView view,
                     resources.view(graph, a.resource, a.range, attachmentViewType(a.range)));
    VkRenderingAttachmentInfo info{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    info.imageView = view;
    info.imageLayout =
        accessInfo(a.depth ? Access::DepthAttachmentWrite : Access::ColorAttachmentWrite).layout;
    info.loadOp = a.load;
    info.storeOp = a.store;
    info.clearValue = a.clear;
    extent.width = std::min(extent.width, std::max(1u, desc.width >> a.range.baseMip));
    extent.height = std::min(extent.height, std::max(1u, desc.height >> a.range.baseMip));
    layers = a.range.layerCount;
    if (a.resolveSource != kInvalidIndex) {
      resolves.push_back({a.resolveSource, view});
    } else if (a.depth) {
      depth = info;
      hasDepth = true;
    } else {
      colors.push_back(info);
      colorResources.push_back(a.resource);
    }
  }
  // Resolve targets attach to their multisampled colour attachment (which is declared first).
  for (const auto& [source, view] : resolves) {
    for (size_t c = 0; c < colors.size(); ++c) {
      if (colorResources[c] != source) continue;
      colors[c].resolveMode = VK_RESOLVE_MODE_AVERAGE_BIT;
      colors[c].resolveImageView = view;
      colors[c].resolveImageLayout = accessInfo(Access::ColorAttachmentWrite).layout;
    }
  }
  VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
  rendering.renderArea = {{0, 0}, extent};
  // Ignored with multiview by the spec; lavapipe 22.3 still sizes its framebuffer by it.
  rendering.layerCount = layers;
  rendering.viewMask = pass.viewMask;
  rendering.colorAttachmentCount = uint32_t(colors.size());
  rendering.pColorAttachments = colors.data();
  rendering.pDepthAttachment = hasDepth ? &depth : nullptr;
  state.vk.vkCmdBeginRendering(commands, &rendering);
  return {};
}

}  // namespace

Status FrameGraph::execute(GraphResources& resources, VkCommandBuffer commands) {
  const GraphState& graph = *state_;
  if (!graph.compiledOk) return Error{"frame graph: execute needs a successful compile first"};
  GraphResources::Impl& physical = *resources.impl_;
  vk::ContextState& state = physical.state;
  PRISM_TRY(physical.prepare(graph));
  PRISM_TRY(createDeclaredViews(graph, physical));

  const auto passCount = uint32_t(graph.compiled.passes.size());
  GraphResources::Impl::TimedFrame* timed = nullptr;
  if (physical.timestamps && passCount > 0) {
    PRISM_TRY_ASSIGN(timed, physical.prepareQueries(passCount));
    state.vk.vkCmdResetQueryPool(commands, timed->pool.get(), 0, 2 * passCount);
  }

  std::vector<VkImageMemoryBarrier2> imageBarriers;
  std::vector<VkBufferMemoryBarrier2> bufferBarriers;
  ExecutionContext context(graph, physical, commands);
  for (uint32_t order = 0; order < passCount; ++order) {
    const PassPlan& pass = graph.compiled.passes[order];
    const detail::PassRecord& record = graph.passes[pass.pass];
    vk::DebugLabel label(state, commands, record.name);
    if (timed) {
      state.vk.vkCmdWriteTimestamp2(commands, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, timed->pool.get(),
                                    2 * order);
      timed->passes.push_back(record.name);
    }
    recordBarriers(state, graph, physical, pass, commands, imageBarriers, bufferBarriers);
    const bool rendering = pass.attachments.count > 0;
    if (rendering) PRISM_TRY(beginRendering(state, graph, physical, pass, commands));
    context.beginPass(record);
    record.node->execute(context);
    if (rendering) state.vk.vkCmdEndRendering(commands);
    if (timed) {
      state.vk.vkCmdWriteTimestamp2(commands, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, timed->pool.get(),
                                    2 * order + 1);
    }
    if (!context.firstError().empty()) {
      return Error{"pass '" + record.name + "': " + context.firstError()};
    }
  }
  recordBarriers(state, graph, physical, graph.compiled.exit, commands, imageBarriers, bufferBarriers);
  physical.finishFrame(graph);
  return {};
}

}  // namespace prism::graph
