// The colour formats the forward and skybox passes draw radiance into: Prism's own RGBA32F
// (tools, files) or what a host picks for its frame (RGBA16F, B10G11R11). Each is a
// pipeline variant (shaders/common/radiance_target.glsl's code), whose writes stop at the
// format's largest finite value.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <optional>
#include <string>

namespace prism::passes {

// The shader's code for `format` (0 RGBA32F, 1 RGBA16F, 2 B10G11R11), or none.
std::optional<uint32_t> radianceTargetCode(VkFormat format);
// The format of a code radianceTargetCode gave.
VkFormat radianceTargetFormat(uint32_t code);
// The pipeline name's suffix for a code: "" (RGBA32F), ".rgba16f", ".b10g11r11".
const char* radianceTargetSuffix(uint32_t code);
// Why `format` cannot be a radiance target, naming it and what is accepted; empty if it can.
std::string radianceTargetProblem(VkFormat format);

}  // namespace prism::passes
