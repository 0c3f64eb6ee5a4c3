// Samples a cube texture at many directions on the GPU (texture(samplerCube, d)), so
// tests check what shaders will really read, not just texel layout.
#pragma once

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <vector>

#include "prism/context.hpp"
#include "vk/resources.hpp"

namespace prism::test {

// `cube` must rest in graph::kSampledRest (RGBA16F, cube-compatible). Level 0, bilinear.
Result<std::vector<glm::vec4>> sampleCube(vk::ContextState& state, const vk::Image& cube,
                                          const std::vector<glm::vec3>& directions);

std::vector<glm::vec3> randomUnitDirections(int count, uint32_t seed);

// Largest angle (radians) between each sampled colour (read as a direction) and the
// direction it was sampled at.
float worstDirectionError(const std::vector<glm::vec3>& directions, const std::vector<glm::vec4>& samples);

}  // namespace prism::test
