// 3D textures on the CPU: baking a procedural pattern into a Volume (a marble or wood
// block to carve objects from), the pattern's colour at a point, and trilinear sampling
// as the GPU's repeating linear sampler does it (the tests' reference).
#pragma once

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "prism/scene/scene.hpp"

namespace prism::scene {

// mix(colorA, colorB, t) for the pattern's value t at `objectPosition` (times its scale);
// white for Pattern::None.
glm::vec3 proceduralColor(const ProceduralTexture& procedural, const glm::vec3& objectPosition);

// size^3 voxels; voxel (x, y, z) holds proceduralColor at ((x, y, z) + 0.5) / size, so the
// volume spans [0, 1)^3 of texture space.
Volume bakeVolume(const ProceduralTexture& procedural, uint32_t size);

// Trilinear with repeat, texel centres at (i + 0.5) / extent.
glm::vec4 sampleVolume(const Volume& volume, const glm::vec3& coordinate);

}  // namespace prism::scene
