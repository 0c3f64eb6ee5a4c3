// RAII Vulkan objects. Each one is created named, destroyed through its context's
// dispatch table, movable and never copied.
#pragma once

#include <vulkan/vulkan.h>

#include <string>
#include <string_view>
#include <utility>

#include "prism/context.hpp"
#include "vk/device_memory.hpp"

namespace prism::vk {

// Destroys any handle Prism owns without memory of its own.
void destroyHandle(vk::ContextState& state, VkImageView handle);
void destroyHandle(vk::ContextState& state, VkSampler handle);
void destroyHandle(vk::ContextState& state, VkShaderModule handle);
void destroyHandle(vk::ContextState& state, VkPipeline handle);
void destroyHandle(vk::ContextState& state, VkPipelineLayout handle);
void destroyHandle(vk::ContextState& state, VkDescriptorSetLayout handle);
void destroyHandle(vk::ContextState& state, VkDescriptorPool handle);
void destroyHandle(vk::ContextState& state, VkCommandPool handle);
void destroyHandle(vk::ContextState& state, VkFence handle);
void destroyHandle(vk::ContextState& state, VkQueryPool handle);

template <typename Handle>
class Owned {
 public:
  Owned() = default;
  Owned(vk::ContextState& state, Handle handle) : state_(&state), handle_(handle) {}
  Owned(Owned&& other) noexcept
      : state_(other.state_), handle_(std::exchange(other.handle_, Handle(VK_NULL_HANDLE))) {}
  Owned& operator=(Owned&& other) noexcept {
    if (this != &other) {
      reset();
      state_ = other.state_;
      handle_ = std::exchange(other.handle_, Handle(VK_NULL_HANDLE));
    }
    return *this;
  }
  ~Owned() { reset(); }

  Handle get() const { return handle_; }
  explicit operator bool() const { return handle_ != VK_NULL_HANDLE; }
  void reset() {
    if (handle_ != VK_NULL_HANDLE) destroyHandle(*state_, handle_);
    handle_ = VK_NULL_HANDLE;
  }

 private:
  vk::ContextState* state_ = nullptr;
  Handle handle_ = VK_NULL_HANDLE;
};

using ImageView = Owned<VkImageView>;
using Sampler = Owned<VkSampler>;
using ShaderModule = Owned<VkShaderModule>;
using Pipeline = Owned<VkPipeline>;
using PipelineLayout = Owned<VkPipelineLayout>;
using DescriptorSetLayout = Owned<VkDescriptorSetLayout>;
using DescriptorPool = Owned<VkDescriptorPool>;
using Fence = Owned<VkFence>;

struct BufferDesc {
  VkDeviceSize size = 0;
  VkBufferUsageFlags usage = 0;
  MemoryUsage memory = MemoryUsage::DeviceLocal;
};

class Buffer {
 public:
  Buffer() = default;
  Buffer(Buffer&& other) noexcept { *this = std::move(other); }
  Buffer& operator=(Buffer&& other) noexcept;
  ~Buffer() { reset(); }

  VkBuffer get() const { return buffer_; }
  VkDeviceSize size() const { return size_; }
  std::byte* mapped() const { return allocation_.mapped; }  // null unless host-visible
  void reset();

 private:
  friend struct ResourceFactory;
  vk::ContextState* state_ = nullptr;
  VkBuffer buffer_ = VK_NULL_HANDLE;
  VkDeviceSize size_ = 0;
  MemoryAllocation allocation_;
};

struct ImageDesc {
  VkImageType type = VK_IMAGE_TYPE_2D;
  VkFormat format = VK_FORMAT_R8G8B8A8_UNORM;
  VkExtent3D extent{1, 1, 1};
  uint32_t mipLevels = 1;
  uint32_t arrayLayers = 1;
  VkImageUsageFlags usage = 0;
  VkImageCreateFlags flags = 0;  // VK_IMAGE_CREATE_CUBE_COMPATIBLE_BIT for cubes
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
};

class Image {
 public:
  Image() = default;
  Image(Image&& other) noexcept { *this = std::move(other); }
  Image& operator=(Image&& other) noexcept;
  ~Image() { reset(); }

  VkImage get() const { return image_; }
  const ImageDesc& desc() const { return desc_; }
  void reset();

 private:
  friend struct ResourceFactory;
  vk::ContextState* state_ = nullptr;
  VkImage image_ = VK_NULL_HANDLE;
  ImageDesc desc_;
  MemoryAllocation allocation_;
};

Result<Buffer> createBuffer(vk::ContextState& state, const BufferDesc& desc, std::string_view name);
Result<Image> createImage(vk::ContextState& state, const ImageDesc& desc, std::string_view name);

// Resources bound to memory someone else owns (the frame graph's aliased heaps); they
// free nothing but themselves.
Result<Buffer> createBufferAt(vk::ContextState& state, const BufferDesc& desc, VkDeviceMemory memory,
                              VkDeviceSize offset, std::string_view name);
Result<Image> createImageAt(vk::ContextState& state, const ImageDesc& desc, VkDeviceMemory memory,
                            VkDeviceSize offset, std::string_view name);

// The create infos Prism uses (optimal tiling, exclusive, starting UNDEFINED), shared
// by creation and memory-requirement queries.
VkImageCreateInfo imageCreateInfo(const ImageDesc& desc);
VkBufferCreateInfo bufferCreateInfo(const BufferDesc& desc);

// A view of `image` with the aspect its format implies. viewType defaults to the
// image's own shape (2D, 2D array, cube when cube-compatible with 6 layers, 3D).
Result<ImageView> createImageView(vk::ContextState& state, const Image& image, std::string_view name,
                                  VkImageSubresourceRange range = {},
                                  VkImageViewType viewType = VK_IMAGE_VIEW_TYPE_MAX_ENUM);
Result<Sampler> createSampler(vk::ContextState& state, const VkSamplerCreateInfo& info,
                              std::string_view name);

VkImageAspectFlags aspectOf(VkFormat format);
// The whole image: every mip and layer.
VkImageSubresourceRange wholeRange(const Image& image);

}  // namespace prism::vk
