// Physical resources for frame graphs: heaps, placed images/buffers, views, persistent
// textures; all cached across frames.
#include "graph/graph_resources_impl.hpp"

#include "prism/try.hpp"
#include "vk/check.hpp"
#include "vk/debug_names.hpp"

namespace prism::graph {

vk::ImageDesc toImageDesc(const TextureDesc& desc, VkImageUsageFlags usage) {
  vk::ImageDesc image;
  image.type = desc.type == TextureType::Tex3D ? VK_IMAGE_TYPE_3D : VK_IMAGE_TYPE_2D;
  image.format = desc.format;
  image.extent = {desc.width, desc.height, desc.type == TextureType::Tex3D ? desc.depth : 1};
  image.mipLevels = desc.mipLevels;
  image.arrayLayers = desc.layers;
  image.usage = usage;
  image.flags = desc.type == TextureType::Cube ? VK_IMAGE_CREATE_CUBE_COMPATIBLE_BIT : 0;
  image.samples = VkSampleCountFlagBits(desc.samples);
  return image;
}

GraphResources::GraphResources(Context& context) : impl_(std::make_unique<Impl>(context)) {}
GraphResources::~GraphResources() = default;

GraphResources::Impl::~Impl() {
  timedFrames.clear();
  // Images and buffers before the heaps they are bound to.
  importedViews.clear();
  for (auto& [lastUse, object] : retired) object.reset();
  images.clear();
  buffers.clear();
  persistent.clear();
  for (Heap& heap : heaps) state.memory->free(heap.memory);
}

void GraphResources::Impl::retireHeapMemory(const vk::MemoryAllocation& memory, uint64_t lastUse) {
  struct Freed {
    Freed(vk::DeviceMemory& from, const vk::MemoryAllocation& freed) : pool(&from), allocation(freed) {}
    Freed(Freed&& other) noexcept : pool(std::exchange(other.pool, nullptr)), allocation(other.allocation) {}
    ~Freed() {
      if (pool) pool->free(allocation);
    }
    vk::DeviceMemory* pool;
    vk::MemoryAllocation allocation;
  };
  retire(Freed(*state.memory, memory), lastUse);
}

void GraphResources::Impl::collectRetired() {
  // In retirement order: what was bound to a heap goes before the heap.
  for (auto& [lastUse, object] : retired) {
    if (lastUse <= completed) object.reset();
  }
  std::erase_if(retired, [](const auto& entry) { return entry.second == nullptr; });
}

VkMemoryRequirements GraphResources::imageRequirements(const TextureDesc& desc,
                                                       VkImageUsageFlags usage) const {
  const VkImageCreateInfo info = vk::imageCreateInfo(toImageDesc(desc, usage));
  VkDeviceImageMemoryRequirements query{VK_STRUCTURE_TYPE_DEVICE_IMAGE_MEMORY_REQUIREMENTS};
  query.pCreateInfo = &info;
  VkMemoryRequirements2 requirements{VK_STRUCTURE_TYPE_MEMORY_REQUIREMENTS_2};
  impl_->state.vk.vkGetDeviceImageMemoryRequirements(impl_->state.device, &query, &requirements);
  return requirements.memoryRequirements;
}

VkMemoryRequirements GraphResources::bufferRequirements(const BufferDesc& desc,
                                                        VkBufferUsageFlags usage) const {
  const VkBufferCreateInfo info = vk::bufferCreateInfo({desc.size, usage});
  VkDeviceBufferMemoryRequirements query{VK_STRUCTURE_TYPE_DEVICE_BUFFER_MEMORY_REQUIREMENTS};
  query.pCreateInfo = &info;
  VkMemoryRequirements2 requirements{VK_STRUCTURE_TYPE_MEMORY_REQUIREMENTS_2};
  impl_->state.vk.vkGetDeviceBufferMemoryRequirements(impl_->state.device, &query, &requirements);
  return requirements.memoryRequirements;
}

VkFormatFeatureFlags GraphResources::formatFeatures(VkFormat format) const {
  VkFormatProperties properties;
  impl_->state.vk.vkGetPhysicalDeviceFormatProperties(impl_->state.physicalDevice, format, &properties);
  return properties.optimalTilingFeatures;
}

bool GraphResources::framesOverlap() const { return impl_->hostFrames; }

Status GraphResources::beginFrame(uint64_t frame, uint64_t completedFrame) {
  Impl& impl = *impl_;
  if (completedFrame >= frame ||
      (impl.hostFrames && (frame < impl.frame || completedFrame < impl.completed))) {
    return Error{
        "GraphResources::beginFrame(" + std::to_string(frame) + ", " + std::to_string(completedFrame) +
        "): frames must not go backwards and the completed frame must be older than the recorded one"};
  }
  impl.hostFrames = true;
  impl.frame = frame;
  impl.completed = completedFrame;
  impl.collectRetired();
  return {};
}

void GraphResources::forgetImage(VkImage image) {
  Impl& impl = *impl_;
  for (auto it = impl.importedViews.begin(); it != impl.importedViews.end();) {
    if (std::get<0>(it->first) != image) {
      ++it;
      continue;
    }
    impl.retire(std::move(it->second.view), it->second.lastFrame);
    it = impl.importedViews.erase(it);
  }
}

bool GraphResources::persistentExists(std::string_view name, const TextureDesc& desc) const {
  const auto it = impl_->persistent.find(name);
  return it != impl_->persistent.end() && it->second.initialized && it->second.desc == desc;
}

const GraphResourceStats& GraphResources::stats() const { return impl_->stats; }

void GraphResources::enableTimestamps(bool enabled) { impl_->timestamps = enabled; }

Result<GraphResources::Impl::TimedFrame*> GraphResources::Impl::prepareQueries(uint32_t passes) {
  // Reuse the pool of a completed frame (its results were there to read); a pool the
  // frame being recorded already used is rewritten by this execution.
  TimedFrame* reusable = nullptr;
  for (TimedFrame& timed : timedFrames) {
    if ((timed.frame <= completed || timed.frame == frame) && (!reusable || timed.frame < reusable->frame))
      reusable = &timed;
  }
  if (!reusable) reusable = &timedFrames.emplace_back();
  reusable->frame = frame;
  reusable->passes.clear();
  if (2 * passes <= reusable->capacity) return reusable;
  VkQueryPoolCreateInfo info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
  info.queryType = VK_QUERY_TYPE_TIMESTAMP;
  info.queryCount = 2 * passes;
  VkQueryPool pool = VK_NULL_HANDLE;
  PRISM_TRY(vk::check(state.vk.vkCreateQueryPool(state.device, &info, state.callbacks, &pool),
                      "vkCreateQueryPool", "graph timestamps"));
  vk::setName(state, pool, "graph.timestamps." + std::to_string(timedFrames.size() - 1));
  reusable->pool = vk::Owned<VkQueryPool>(state, pool);
  reusable->capacity = 2 * passes;
  return reusable;
}

Result<std::vector<PassTiming>> GraphResources::passTimings() const {
  const Impl& impl = *impl_;
  const Impl::TimedFrame* newest = nullptr;
  for (const Impl::TimedFrame& timed : impl.timedFrames) {
    const bool readable = !impl.hostFrames || timed.frame <= impl.completed;
    if (readable && !timed.passes.empty() && (!newest || timed.frame > newest->frame)) newest = &timed;
  }
  if (!impl.timestamps || newest == nullptr)
    return Error{"graph timestamps: none recorded by a completed frame (enableTimestamps)"};
  std::vector<uint64_t> ticks(newest->passes.size() * 2);
  PRISM_TRY(vk::check(
      impl.state.vk.vkGetQueryPoolResults(impl.state.device, newest->pool.get(), 0, uint32_t(ticks.size()),
                                          ticks.size() * sizeof(uint64_t), ticks.data(), sizeof(uint64_t),
                                          VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT),
      "vkGetQueryPoolResults", "graph timestamps"));
  const double period = impl.state.properties.limits.timestampPeriod;  // nanoseconds per tick
  std::vector<PassTiming> timings;
  for (size_t i = 0; i < newest->passes.size(); ++i) {
    timings.push_back({newest->passes[i], double(ticks[2 * i + 1] - ticks[2 * i]) * period * 1e-6});
  }
  return timings;
}

VkImage GraphResources::persistentImage(std::string_view name) const {
  const auto it = impl_->persistent.find(name);
  return it == impl_->persistent.end() ? VK_NULL_HANDLE : it->second.entry.image.get();
}

Status GraphResources::Impl::prepareHeaps(const CompiledGraph& plan) {
  for (size_t i = 0; i < plan.heaps.size(); ++i) {
    const HeapPlan& wanted = plan.heaps[i];
    if (i < heaps.size() && heaps[i].plan.memoryTypeBits == wanted.memoryTypeBits &&
        heaps[i].plan.images == wanted.images && heaps[i].plan.size >= wanted.size &&
        heaps[i].plan.alignment >= wanted.alignment) {
      continue;
    }
    // Outgrown: whatever was bound to the old heap goes with it, once no frame in flight
    // uses them (this frame's earlier graphs may have).
    auto retireBoundToHeap = [&](auto& entries) {
      for (auto it = entries.begin(); it != entries.end();) {
        if (std::get<0>(it->first) != i) {
          ++it;
          continue;
        }
        retire(std::move(it->second), frame);
        it = entries.erase(it);
      }
    };
    retireBoundToHeap(images);
    retireBoundToHeap(buffers);
    // The slot is emptied first: if the new heap cannot be allocated, nothing refers to
    // the retired one (the next execute tries again).
    if (i < heaps.size()) retireHeapMemory(std::exchange(heaps[i], Heap{}).memory, frame);
    const VkMemoryRequirements requirements{wanted.size, wanted.alignment, wanted.memoryTypeBits};
    PRISM_TRY_ASSIGN(
        vk::MemoryAllocation memory,
        state.memory->allocate(requirements, vk::MemoryUsage::DeviceLocal,
                               wanted.images ? vk::ResourceTiling::Optimal : vk::ResourceTiling::Linear,
                               "frame graph transient heap " + std::to_string(i)));
    if (i >= heaps.size()) heaps.resize(i + 1);
    heaps[i] = {memory, wanted};
    stats.heapsAllocated++;
  }
  return {};
}

Result<GraphResources::Impl::ImageEntry*> GraphResources::Impl::transientImage(
    const detail::ResourceRecord& record, const ResourcePlan& plan) {
  const TextureDesc& d = record.textureDesc;
  const ImageKey key{plan.heap, plan.offset, uint32_t(d.type), d.format, d.width,
                     d.height,  d.depth,     d.mipLevels,      d.layers, plan.imageUsage};
  auto it = images.find(key);
  if (it == images.end()) {
    const Heap& heap = heaps[plan.heap];
    PRISM_TRY_ASSIGN(vk::Image image,
                     vk::createImageAt(state, toImageDesc(d, plan.imageUsage), heap.memory.memory,
                                       heap.memory.offset + plan.offset, record.name));
    stats.imagesCreated++;
    it = images.emplace(key, ImageEntry{std::move(image), {}, plan.imageUsage, 0}).first;
  }
  it->second.lastFrame = frame;
  return &it->second;
}

Result<GraphResources::Impl::ImageEntry*> GraphResources::Impl::persistentImage(
    const detail::ResourceRecord& record) {
  auto it = persistent.find(record.name);
  if (it != persistent.end() && it->second.desc == record.textureDesc) return &it->second.entry;
  // Persistent images take every usage their format allows: later frames may use them
  // differently, and recreating would lose the history.
  VkFormatProperties properties;
  state.vk.vkGetPhysicalDeviceFormatProperties(state.physicalDevice, record.textureDesc.format, &properties);
  const VkFormatFeatureFlags features = properties.optimalTilingFeatures;
  VkImageUsageFlags usage = VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  if (features & VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT) usage |= VK_IMAGE_USAGE_SAMPLED_BIT;
  if (features & VK_FORMAT_FEATURE_STORAGE_IMAGE_BIT) usage |= VK_IMAGE_USAGE_STORAGE_BIT;
  if (features & VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT) usage |= VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
  if (features & VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT)
    usage |= VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT;
  PRISM_TRY_ASSIGN(vk::Image image,
                   vk::createImage(state, toImageDesc(record.textureDesc, usage), record.name));
  stats.imagesCreated++;
  if (it != persistent.end()) {
    retire(std::move(it->second), frame);  // recreated: earlier frames may still read the old one
    persistent.erase(it);
  }
  it = persistent
           .emplace(record.name,
                    PersistentEntry{record.textureDesc, ImageEntry{std::move(image), {}, usage, 0}, false})
           .first;
  return &it->second.entry;
}

Result<VkBuffer> GraphResources::Impl::transientBuffer(const detail::ResourceRecord& record,
                                                       const ResourcePlan& plan) {
  const BufferKey key{plan.heap, plan.offset, record.bufferDesc.size, plan.bufferUsage};
  auto it = buffers.find(key);
  if (it == buffers.end()) {
    const Heap& heap = heaps[plan.heap];
    PRISM_TRY_ASSIGN(vk::Buffer buffer,
                     vk::createBufferAt(state, {record.bufferDesc.size, plan.bufferUsage}, heap.memory.memory,
                                        heap.memory.offset + plan.offset, record.name));
    stats.buffersCreated++;
    it = buffers.emplace(key, BufferEntry{std::move(buffer), 0}).first;
  }
  it->second.lastFrame = frame;
  return it->second.buffer.get();
}

Status GraphResources::Impl::prepare(const detail::GraphState& graph) {
  if (!hostFrames) {
    ++frame;
    completed = frame - 1;
    collectRetired();
  }
  const CompiledGraph& plan = graph.compiled;
  PRISM_TRY(prepareHeaps(plan));
  frameImages.assign(graph.resources.size(), VK_NULL_HANDLE);
  frameBuffers.assign(graph.resources.size(), VK_NULL_HANDLE);
  frameEntries.assign(graph.resources.size(), nullptr);
  for (uint32_t r = 0; r < graph.resources.size(); ++r) {
    const detail::ResourceRecord& record = graph.resources[r];
    const ResourcePlan& resourcePlan = plan.resources[r];
    if (resourcePlan.culled && record.kind != ResourceKind::Imported) continue;
    if (record.kind == ResourceKind::Imported) {
      frameImages[r] = record.texture ? record.importedTexture.image : VK_NULL_HANDLE;
      frameBuffers[r] = record.texture ? VK_NULL_HANDLE : record.importedBuffer.buffer;
    } else if (record.texture) {
      PRISM_TRY_ASSIGN(ImageEntry * entry, record.kind == ResourceKind::Persistent
                                               ? persistentImage(record)
                                               : transientImage(record, resourcePlan));
      frameEntries[r] = entry;
      frameImages[r] = entry->image.get();
    } else {
      PRISM_TRY_ASSIGN(frameBuffers[r], transientBuffer(record, resourcePlan));
    }
  }
  // Physical resources no graph has used for a while go, once their last frame finished.
  constexpr uint64_t kEvictAfterFrames = 4;
  auto evictable = [&](uint64_t lastFrame) {
    return lastFrame + kEvictAfterFrames < frame && lastFrame <= completed;
  };
  std::erase_if(images, [&](const auto& entry) { return evictable(entry.second.lastFrame); });
  std::erase_if(buffers, [&](const auto& entry) { return evictable(entry.second.lastFrame); });
  // Headless callers may destroy an imported image right after its frame (and get its handle
  // value again): views of host images outlive their frame only for hosts that beginFrame.
  std::erase_if(importedViews, [&](const auto& entry) {
    return hostFrames ? evictable(entry.second.lastFrame) : entry.second.lastFrame < frame;
  });
  return {};
}

Result<VkImageView> GraphResources::Impl::view(const detail::GraphState& graph, uint32_t r, Subresource range,
                                               VkImageViewType type) {
  const detail::ResourceRecord& record = graph.resources[r];
  const TextureDesc& desc = record.textureDesc;
  if (range.mipCount == Subresource::kAll) range.mipCount = desc.mipLevels - range.baseMip;
  if (range.layerCount == Subresource::kAll) range.layerCount = desc.layers - range.baseLayer;
  if (type == VK_IMAGE_VIEW_TYPE_MAX_ENUM) {
    type = desc.type == TextureType::Tex3D ? VK_IMAGE_VIEW_TYPE_3D
           : desc.type == TextureType::Cube && range.layerCount % 6 == 0
               ? (range.layerCount == 6 ? VK_IMAGE_VIEW_TYPE_CUBE : VK_IMAGE_VIEW_TYPE_CUBE_ARRAY)
           : range.layerCount > 1 ? VK_IMAGE_VIEW_TYPE_2D_ARRAY
                                  : VK_IMAGE_VIEW_TYPE_2D;
  }
  const VkImageSubresourceRange vkRange{vk::aspectOf(desc.format), range.baseMip, range.mipCount,
                                        range.baseLayer, range.layerCount};
  const std::string name = record.name + ".view";
  const ViewKey key{range, type};
  ImageEntry* entry = frameEntries[r];
  if (entry == nullptr) {  // imported: kept while the host keeps using the image
    const ImportedViewKey importedKey{frameImages[r], desc.format, key};
    auto imported = importedViews.find(importedKey);
    if (imported == importedViews.end()) {
      VkImageViewCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
      info.image = frameImages[r];
      info.viewType = type;
      info.format = desc.format;
      info.subresourceRange = vkRange;
      VkImageView view = VK_NULL_HANDLE;
      PRISM_TRY(vk::check(state.vk.vkCreateImageView(state.device, &info, state.callbacks, &view),
                          "vkCreateImageView", name));
      vk::setName(state, view, name);
      stats.imageViewsCreated++;
      imported = importedViews.emplace(importedKey, ImportedView{vk::ImageView(state, view), 0}).first;
    }
    imported->second.lastFrame = frame;
    return imported->second.view.get();
  }
  auto it = entry->views.find(key);
  if (it == entry->views.end()) {
    PRISM_TRY_ASSIGN(vk::ImageView view, vk::createImageView(state, entry->image, name, vkRange, type));
    stats.imageViewsCreated++;
    it = entry->views.emplace(key, std::move(view)).first;
  }
  return it->second.get();
}

void GraphResources::Impl::finishFrame(const detail::GraphState& graph) {
  for (uint32_t r = 0; r < graph.resources.size(); ++r) {
    const detail::ResourceRecord& record = graph.resources[r];
    if (record.kind != ResourceKind::Persistent || graph.compiled.resources[r].culled) continue;
    if (auto it = persistent.find(record.name); it != persistent.end()) it->second.initialized = true;
  }
}

}  // namespace prism::graph
