// Procedural noise and patterns, the CPU references of shaders/common/procedural.glsl:
// the same integer lattice hash, so GPU and CPU differ only by float rounding.
#pragma once

#include <glm/vec3.hpp>

#include <cstdint>

namespace prism::math {

// A well-mixed 32-bit hash of a lattice point (wrapping arithmetic, as in GLSL).
uint32_t latticeHash(int32_t x, int32_t y, int32_t z);

// Noise in [0, 1]: lattice values, quintic interpolation.
float valueNoise(const glm::vec3& p);
// Perlin-style gradient noise, about [-1, 1] (12 edge gradients, quintic fade).
float gradientNoise(const glm::vec3& p);
// Fractal sum of `octaves` gradient noises (lacunarity 2, gain 0.5), normalized to about [-1, 1].
float fbm(const glm::vec3& p, uint32_t octaves);

// scene::Pattern's value t in [0, 1] at p (already times the material's scale):
// 1 checker, 2 value noise, 3 gradient noise, 4 fBm, 5 marble, 6 wood; 0 for none.
float patternValue(uint32_t pattern, const glm::vec3& p, uint32_t octaves);

}  // namespace prism::math
