#include "vk/resources.hpp"

#include "vk/check.hpp"
#include "vk/context_state.hpp"
#include "vk/debug_names.hpp"

namespace prism::vk {

#define PRISM_DESTROY(Handle, function)                        \
  void destroyHandle(vk::ContextState& state, Handle handle) { \
    state.vk.function(state.device, handle, state.callbacks);  \
  }
PRISM_DESTROY(VkImageView, vkDestroyImageView)
PRISM_DESTROY(VkSampler, vkDestroySampler)
PRISM_DESTROY(VkShaderModule, vkDestroyShaderModule)
PRISM_DESTROY(VkPipeline, vkDestroyPipeline)
PRISM_DESTROY(VkPipelineLayout, vkDestroyPipelineLayout)
PRISM_DESTROY(VkDescriptorSetLayout, vkDestroyDescriptorSetLayout)
PRISM_DESTROY(VkDescriptorPool, vkDestroyDescriptorPool)
PRISM_DESTROY(VkCommandPool, vkDestroyCommandPool)
PRISM_DESTROY(VkFence, vkDestroyFence)
PRISM_DESTROY(VkQueryPool, vkDestroyQueryPool)
#undef PRISM_DESTROY

Buffer& Buffer::operator=(Buffer&& other) noexcept {
  if (this != &other) {
    reset();
    state_ = other.state_;
    buffer_ = std::exchange(other.buffer_, VK_NULL_HANDLE);
    size_ = other.size_;
    allocation_ = std::exchange(other.allocation_, {});
  }
  return *this;
}

void Buffer::reset() {
  if (buffer_ != VK_NULL_HANDLE) state_->vk.vkDestroyBuffer(state_->device, buffer_, state_->callbacks);
  if (allocation_.valid()) state_->memory->free(allocation_);
  buffer_ = VK_NULL_HANDLE;
  allocation_ = {};
}

Image& Image::operator=(Image&& other) noexcept {
  if (this != &other) {
    reset();
    state_ = other.state_;
    image_ = std::exchange(other.image_, VK_NULL_HANDLE);
    desc_ = other.desc_;
    allocation_ = std::exchange(other.allocation_, {});
  }
  return *this;
}

void Image::reset() {
  if (image_ != VK_NULL_HANDLE) state_->vk.vkDestroyImage(state_->device, image_, state_->callbacks);
  if (allocation_.valid()) state_->memory->free(allocation_);
  image_ = VK_NULL_HANDLE;
  allocation_ = {};
}

VkBufferCreateInfo bufferCreateInfo(const BufferDesc& desc) {
  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = desc.size;
  info.usage = desc.usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  return info;
}

VkImageCreateInfo imageCreateInfo(const ImageDesc& desc) {
  VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  info.flags = desc.flags;
  info.imageType = desc.type;
  info.format = desc.format;
  info.extent = desc.extent;
  info.mipLevels = desc.mipLevels;
  info.arrayLayers = desc.arrayLayers;
  info.samples = desc.samples;
  info.tiling = VK_IMAGE_TILING_OPTIMAL;
  info.usage = desc.usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  return info;
}

namespace {
std::string label(std::string_view kind, std::string_view name) {
  return std::string(kind) + " '" + std::string(name) + "'";
}
}  // namespace

// Creates a buffer or image and binds it: to `placed` memory when given (it then owns
// no memory), else to a fresh allocation of its own.
struct ResourceFactory {
  static Result<Buffer> buffer(vk::ContextState& state, const BufferDesc& desc,
                               const MemoryAllocation* placed, std::string_view name) {
    if (desc.size == 0) return Error{"createBuffer (" + label("buffer", name) + "): size is 0"};
    const VkBufferCreateInfo info = bufferCreateInfo(desc);
    Buffer buffer;
    buffer.state_ = &state;
    buffer.size_ = desc.size;
    PRISM_TRY(check(state.vk.vkCreateBuffer(state.device, &info, state.callbacks, &buffer.buffer_),
                    "vkCreateBuffer", label("buffer", name)));
    MemoryAllocation memory;
    if (placed != nullptr) {
      memory = *placed;
    } else {
      VkMemoryRequirements requirements;
      state.vk.vkGetBufferMemoryRequirements(state.device, buffer.buffer_, &requirements);
      PRISM_TRY_ASSIGN(
          buffer.allocation_,
          state.memory->allocate(requirements, desc.memory, ResourceTiling::Linear, label("buffer", name)));
      memory = buffer.allocation_;
    }
    PRISM_TRY(check(state.vk.vkBindBufferMemory(state.device, buffer.buffer_, memory.memory, memory.offset),
                    "vkBindBufferMemory", label("buffer", name)));
    setName(state, buffer.buffer_, name);
    return buffer;
  }

  static Result<Image> image(vk::ContextState& state, const ImageDesc& desc, const MemoryAllocation* placed,
                             std::string_view name) {
    const VkImageCreateInfo info = imageCreateInfo(desc);
    Image image;
    image.state_ = &state;
    image.desc_ = desc;
    PRISM_TRY(check(state.vk.vkCreateImage(state.device, &info, state.callbacks, &image.image_),
                    "vkCreateImage", label("image", name)));
    MemoryAllocation memory;
    if (placed != nullptr) {
      memory = *placed;
    } else {
      VkMemoryRequirements requirements;
      state.vk.vkGetImageMemoryRequirements(state.device, image.image_, &requirements);
      PRISM_TRY_ASSIGN(image.allocation_,
                       state.memory->allocate(requirements, MemoryUsage::DeviceLocal, ResourceTiling::Optimal,
                                              label("image", name)));
      memory = image.allocation_;
    }
    PRISM_TRY(check(state.vk.vkBindImageMemory(state.device, image.image_, memory.memory, memory.offset),
                    "vkBindImageMemory", label("image", name)));
    setName(state, image.image_, name);
    return image;
  }
};

Result<Buffer> createBuffer(vk::ContextState& state, const BufferDesc& desc, std::string_view name) {
  return ResourceFactory::buffer(state, desc, nullptr, name);
}

Result<Buffer> createBufferAt(vk::ContextState& state, const BufferDesc& desc, VkDeviceMemory memory,
                              VkDeviceSize offset, std::string_view name) {
  const MemoryAllocation placed{memory, offset};
  return ResourceFactory::buffer(state, desc, &placed, name);
}

Result<Image> createImage(vk::ContextState& state, const ImageDesc& desc, std::string_view name) {
  return ResourceFactory::image(state, desc, nullptr, name);
}

Result<Image> createImageAt(vk::ContextState& state, const ImageDesc& desc, VkDeviceMemory memory,
                            VkDeviceSize offset, std::string_view name) {
  const MemoryAllocation placed{memory, offset};
  return ResourceFactory::image(state, desc, &placed, name);
}

VkImageAspectFlags aspectOf(VkFormat format) {
  switch (format) {
    case VK_FORMAT_D16_UNORM:
    case VK_FORMAT_D32_SFLOAT:
    case VK_FORMAT_X8_D24_UNORM_PACK32:
      return VK_IMAGE_ASPECT_DEPTH_BIT;
    case VK_FORMAT_D16_UNORM_S8_UINT:
    case VK_FORMAT_D24_UNORM_S8_UINT:
    case VK_FORMAT_D32_SFLOAT_S8_UINT:
      return VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT;
    case VK_FORMAT_S8_UINT:
      return VK_IMAGE_ASPECT_STENCIL_BIT;
    default:
      return VK_IMAGE_ASPECT_COLOR_BIT;
  }
}

VkImageSubresourceRange wholeRange(const Image& image) {
  return {aspectOf(image.desc().format), 0, image.desc().mipLevels, 0, image.desc().arrayLayers};
}

Result<ImageView> createImageView(vk::ContextState& state, const Image& image, std::string_view name,
                                  VkImageSubresourceRange range, VkImageViewType viewType) {
  const ImageDesc& desc = image.desc();
  if (range.aspectMask == 0) range = wholeRange(image);
  if (viewType == VK_IMAGE_VIEW_TYPE_MAX_ENUM) {
    const bool cube = (desc.flags & VK_IMAGE_CREATE_CUBE_COMPATIBLE_BIT) && range.layerCount == 6;
    viewType = desc.type == VK_IMAGE_TYPE_3D ? VK_IMAGE_VIEW_TYPE_3D
               : cube                        ? VK_IMAGE_VIEW_TYPE_CUBE
               : range.layerCount > 1        ? VK_IMAGE_VIEW_TYPE_2D_ARRAY
                                             : VK_IMAGE_VIEW_TYPE_2D;
  }
  VkImageViewCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  info.image = image.get();
  info.viewType = viewType;
  info.format = desc.format;
  info.subresourceRange = range;
  VkImageView view = VK_NULL_HANDLE;
  PRISM_TRY(check(state.vk.vkCreateImageView(state.device, &info, state.callbacks, &view),
                  "vkCreateImageView", "view '" + std::string(name) + "'"));
  setName(state, view, name);
  return ImageView(state, view);
}

Result<Sampler> createSampler(vk::ContextState& state, const VkSamplerCreateInfo& info,
                              std::string_view name) {
  VkSampler sampler = VK_NULL_HANDLE;
  PRISM_TRY(check(state.vk.vkCreateSampler(state.device, &info, state.callbacks, &sampler), "vkCreateSampler",
                  "sampler '" + std::string(name) + "'"));
  setName(state, sampler, name);
  return Sampler(state, sampler);
}

}  // namespace prism::vk
