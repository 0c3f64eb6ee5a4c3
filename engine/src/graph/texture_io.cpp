#include "graph/texture_io.hpp"

#include <glm/gtc/packing.hpp>

#include <cstring>
#include <optional>
#include <string>

#include "graph/graph_resources_impl.hpp"
#include "prism/try.hpp"

namespace prism::graph {
namespace {
constexpr VkImageUsageFlags kUsage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT |
                                     VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
                                     VK_IMAGE_USAGE_TRANSFER_DST_BIT;
}  // namespace

Result<vk::Image> recordFloatTexture(vk::ContextState& state, VkCommandBuffer commands,
                                     const TextureDesc& desc, std::span<const ImageRgba32f> layers,
                                     std::string_view name, std::vector<vk::Buffer>& staging) {
  const bool full = desc.format == VK_FORMAT_R32G32B32A32_SFLOAT;
  if (!full && desc.format != VK_FORMAT_R16G16B16A16_SFLOAT)
    return Error{std::string(name) + ": a float texture is RGBA32F or RGBA16F"};
  if (layers.size() > desc.layers) return Error{std::string(name) + ": more images than layers"};
  for (uint32_t layer = 0; layer < layers.size(); ++layer) {
    const ImageRgba32f& source = layers[layer];
    if (source.width != desc.width || source.height != desc.height) {
      return Error{std::string(name) + ": layer " + std::to_string(layer) + " is " +
                   std::to_string(source.width) + "x" + std::to_string(source.height) + ", the texture is " +
                   std::to_string(desc.width) + "x" + std::to_string(desc.height)};
    }
  }
  PRISM_TRY_ASSIGN(vk::Image image, vk::createImage(state, toImageDesc(desc, kUsage), name));
  for (uint32_t layer = 0; layer < desc.layers; ++layer) {
    const bool uploaded = layer < layers.size();
    if (uploaded) {
      const std::vector<float>& floats = layers[layer].pixels;
      std::vector<uint16_t> halves(full ? 0 : floats.size());
      for (size_t i = 0; i < halves.size(); ++i) halves[i] = glm::packHalf1x16(floats[i]);
      PRISM_TRY(vk::recordImageUpload(
          state, commands, image, 0, layer,
          full ? std::as_bytes(std::span(floats)) : std::as_bytes(std::span(halves)), kSampledRest, staging));
    }
    // Whatever was not uploaded still needs to leave UNDEFINED for the rest state.
    const VkImageSubresourceRange range{VK_IMAGE_ASPECT_COLOR_BIT, uploaded ? 1u : 0u,
                                        uploaded ? desc.mipLevels - 1 : desc.mipLevels, layer, 1};
    if (range.levelCount > 0) vk::imageBarrier(state, commands, image.get(), range, {}, kSampledRest);
  }
  return image;
}

Result<vk::Image> createFloatTexture(vk::ContextState& state, const TextureDesc& desc,
                                     std::span<const ImageRgba32f> layers, std::string_view name) {
  std::vector<vk::Buffer> staging;
  std::optional<Result<vk::Image>> recorded;
  PRISM_TRY(vk::submitOneShot(state, "prism.texture_upload", [&](VkCommandBuffer commands) {
    recorded = recordFloatTexture(state, commands, desc, layers, name, staging);
  }));
  return std::move(*recorded);
}

Result<ImageRgba32f> readFloatTexture(vk::ContextState& state, const vk::Image& image, uint32_t mip,
                                      uint32_t layer) {
  PRISM_TRY_ASSIGN(const std::vector<std::byte> bytes, vk::readImage(state, image, mip, layer, kSampledRest));
  const uint32_t width = std::max(1u, image.desc().extent.width >> mip);
  const uint32_t height = std::max(1u, image.desc().extent.height >> mip);
  ImageRgba32f result = ImageRgba32f::filled(width, height, 0, 0, 0, 0);
  if (image.desc().format == VK_FORMAT_R32G32B32A32_SFLOAT) {
    std::memcpy(result.pixels.data(), bytes.data(), result.pixels.size() * sizeof(float));
    return result;
  }
  std::vector<uint16_t> halves(result.pixels.size());
  std::memcpy(halves.data(), bytes.data(), halves.size() * sizeof(uint16_t));
  for (size_t i = 0; i < halves.size(); ++i) result.pixels[i] = glm::unpackHalf1x16(halves[i]);
  return result;
}

Result<CubeRgba32f> readFloatCube(vk::ContextState& state, const vk::Image& image, uint32_t mip) {
  CubeRgba32f cube;
  cube.size = std::max(1u, image.desc().extent.width >> mip);
  for (uint32_t face = 0; face < 6; ++face) {
    PRISM_TRY_ASSIGN(cube.faces[face], readFloatTexture(state, image, mip, face));
  }
  return cube;
}

ImportedTexture importRested(const vk::Image& image, const TextureDesc& desc) {
  ImportedTexture imported;
  imported.image = image.get();
  imported.desc = desc;
  imported.desc.format = image.desc().format;
  imported.usage = image.desc().usage;
  imported.entry = {kSampledRest.layout, kSampledRest.stage, kSampledRest.access};
  return imported;
}

}  // namespace prism::graph
