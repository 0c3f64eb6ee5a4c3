// The trilinear samplers Prism's filtering passes share (clamped, or repeating in u for
// equirect images whose left and right edges meet).
#pragma once

#include "prism/context.hpp"
#include "vk/resources.hpp"

namespace prism::passes {

Result<vk::Sampler> createLinearSampler(Context::State& state, bool repeatU, std::string_view name);

}  // namespace prism::passes
