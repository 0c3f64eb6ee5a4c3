// A texture a host has Prism upload from CPU images (an environment image, a cube's six
// faces): kRadianceFormat (RGBA32F), mip 0 of each given layer filled, every subresource resting in
// SHADER_READ_ONLY_OPTIMAL. The copies are recorded into a command buffer the host gives
// and submits (Prism submits nothing); the staging memory stays until releaseStaging(),
// which the host calls once that submission has completed. Graphs use it through
// import(), so the passes that read it (and fill its mips) are ordered after the copies.
#pragma once

#include <vulkan/vulkan.h>

#include <memory>
#include <span>
#include <string_view>

#include "prism/context.hpp"
#include "prism/graph/resources.hpp"
#include "prism/image.hpp"

namespace prism::graph {

class UploadedTexture {
 public:
  // `desc` any format (kRadianceFormat is used), any mip count; `layers` fill mip 0 of layers
  // 0..n-1 (each desc.width x desc.height).
  static Result<UploadedTexture> record(Context& context, const TextureDesc& desc,
                                        std::span<const ImageRgba32f> layers, VkCommandBuffer commands,
                                        std::string_view name);

  VkImage image() const;
  // The texture as a graph import that starts and ends sampled.
  ImportedTexture import() const;
  void releaseStaging();

 private:
  struct Impl;  // the image and its staging
  std::shared_ptr<Impl> impl_;
};

}  // namespace prism::graph
