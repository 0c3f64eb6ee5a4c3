// The linear samplers Prism's filtering passes share (clamped, or repeating in u for
// equirect images whose left and right edges meet); trilinear unless told otherwise.
#pragma once

#include "prism/context.hpp"
#include "vk/resources.hpp"

namespace prism::passes {

Result<vk::Sampler> createLinearSampler(vk::ContextState& state, bool repeatU, std::string_view name,
                                        VkSamplerMipmapMode mipmapMode = VK_SAMPLER_MIPMAP_MODE_LINEAR);

}  // namespace prism::passes
