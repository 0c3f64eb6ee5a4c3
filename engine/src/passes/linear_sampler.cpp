#include "passes/linear_sampler.hpp"

namespace prism::passes {

Result<vk::Sampler> createLinearSampler(vk::ContextState& state, bool repeatU, std::string_view name,
                                        VkSamplerMipmapMode mipmapMode) {
  VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  info.magFilter = VK_FILTER_LINEAR;
  info.minFilter = VK_FILTER_LINEAR;
  info.mipmapMode = mipmapMode;
  info.addressModeU = repeatU ? VK_SAMPLER_ADDRESS_MODE_REPEAT : VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  info.addressModeV = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  info.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  info.maxLod = VK_LOD_CLAMP_NONE;
  return vk::createSampler(state, info, name);
}

}  // namespace prism::passes
