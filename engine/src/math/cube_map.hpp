// Cube-map directions, exactly as the Vulkan spec's cube map face selection table
// ("Cube Map Face Selection and Transformations"): faces are array layers 0..5 =
// +X, -X, +Y, -Y, +Z, -Z; the major axis picks the face, (sc, tc, ma) come from the
// table, and s = (sc / |ma| + 1) / 2, t = (tc / |ma| + 1) / 2, s to the right and t
// down the face image. shaders/common/cube_map.glsl is the same code for the GPU.
#pragma once

#include <glm/vec3.hpp>

#include <cstdint>

namespace prism::math {

enum class CubeFace : uint32_t { PositiveX, NegativeX, PositiveY, NegativeY, PositiveZ, NegativeZ };

struct CubeCoord {
  CubeFace face;
  float s;  // [0, 1], left to right in the face image
  float t;  // [0, 1], top to bottom
};

// The face and (s, t) that texture(samplerCube, direction) reads. Ties between equal
// components go to X before Y before Z. `direction` need not be normalized (not zero).
CubeCoord cubeCoordFromDirection(const glm::vec3& direction);

// The inverse: the unit direction through (s, t) of `face`.
glm::vec3 directionFromCubeCoord(const CubeCoord& coord);

// The direction through the centre of texel (x, y) of a face of `size` x `size` texels.
glm::vec3 cubeTexelDirection(CubeFace face, uint32_t x, uint32_t y, uint32_t size);

// Solid angle (steradians) that texel (x, y) of a `size` x `size` face subtends; the
// texels of all six faces sum to 4 pi.
double cubeTexelSolidAngle(uint32_t x, uint32_t y, uint32_t size);

}  // namespace prism::math
