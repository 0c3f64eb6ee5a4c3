// Float textures (RGBA32F, or RGBA16F) to and from CPU images (headless contexts): what tools and tests use
// to bring environment images into a frame graph and to read results back.
#pragma once

#include "prism/graph/resources.hpp"
#include "prism/image.hpp"
#include "vk/commands.hpp"
#include "vk/resources.hpp"

namespace prism::graph {

// Where these textures rest between uses: sampled by compute or fragment shaders.
inline constexpr ResourceState kSampledRest{
    VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
    VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
    VK_ACCESS_2_SHADER_SAMPLED_READ_BIT};

// A texture described by `desc` (RGBA32F or RGBA16F), usable as sampled, storage,
// colour attachment and transfer source/destination. `layers` (when given) fill mip 0 of layers
// 0..n-1; every subresource ends in kSampledRest.
Result<vk::Image> createFloatTexture(vk::ContextState& state, const TextureDesc& desc,
                                     std::span<const ImageRgba32f> layers, std::string_view name);

// The same recorded into `commands` (any context), its staging appended to `staging`,
// which must outlive the submission.
Result<vk::Image> recordFloatTexture(vk::ContextState& state, VkCommandBuffer commands,
                                     const TextureDesc& desc, std::span<const ImageRgba32f> layers,
                                     std::string_view name, std::vector<vk::Buffer>& staging);

// Mip `mip` of layer `layer`, decoded to float. The image must rest in kSampledRest.
Result<ImageRgba32f> readFloatTexture(vk::ContextState& state, const vk::Image& image, uint32_t mip,
                                      uint32_t layer);

// Mip `mip` of all six faces of a cube image, decoded to float (kSampledRest).
Result<CubeRgba32f> readFloatCube(vk::ContextState& state, const vk::Image& image, uint32_t mip);

// The image as a frame graph import that starts and ends in kSampledRest.
ImportedTexture importRested(const vk::Image& image, const TextureDesc& desc);

}  // namespace prism::graph
