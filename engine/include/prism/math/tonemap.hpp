// Display mappings of scene-referred linear radiance, the CPU references of
// shaders/common/tonemap.glsl. Inputs are already scaled by the exposure; outputs are
// linear display values in [0, 1] (before the sRGB encoding).
#pragma once

#include <glm/vec3.hpp>

#include <cstdint>
#include <optional>
#include <string_view>

namespace prism::math {

enum class Tonemap : uint32_t {
  None = 0,      // radiance as is
  Aces = 1,      // Stephen Hill's fit of ACES RRT + sRGB ODT
  Reinhard = 2,  // c / (1 + c) per channel
  Neutral = 3,   // Khronos PBR Neutral
};

glm::vec3 tonemap(Tonemap mapping, const glm::vec3& radiance);

// "none", "aces", "reinhard", "neutral".
std::optional<Tonemap> tonemapFromName(std::string_view name);

}  // namespace prism::math
