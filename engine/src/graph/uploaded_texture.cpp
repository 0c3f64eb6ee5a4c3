#include "prism/graph/uploaded_texture.hpp"

#include <vector>

#include "graph/texture_io.hpp"
#include "prism/try.hpp"
#include "vk/context_state.hpp"

namespace prism::graph {

struct UploadedTexture::Impl {
  vk::Image image;
  TextureDesc desc;
  std::vector<vk::Buffer> staging;
};

Result<UploadedTexture> UploadedTexture::record(Context& context, const TextureDesc& desc,
                                                std::span<const ImageRgba32f> layers,
                                                VkCommandBuffer commands, std::string_view name) {
  if (commands == VK_NULL_HANDLE)
    return Error{std::string(name) + ": no command buffer to record the upload into"};
  auto impl = std::make_shared<Impl>();
  impl->desc = desc;
  impl->desc.format = kRadianceFormat;
  PRISM_TRY_ASSIGN(impl->image, recordFloatTexture(vk::stateOf(context), commands, impl->desc, layers, name,
                                                   impl->staging));
  UploadedTexture texture;
  texture.impl_ = std::move(impl);
  return texture;
}

VkImage UploadedTexture::image() const { return impl_->image.get(); }

ImportedTexture UploadedTexture::import() const { return importRested(impl_->image, impl_->desc); }

void UploadedTexture::releaseStaging() { impl_->staging.clear(); }

}  // namespace prism::graph
