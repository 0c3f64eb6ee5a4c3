#include "scene/volume_texture.hpp"

#include <glm/common.hpp>

#include <cmath>

#include "math/procedural.hpp"

namespace prism::scene {

glm::vec3 proceduralColor(const ProceduralTexture& procedural, const glm::vec3& objectPosition) {
  if (procedural.pattern == Pattern::None) return glm::vec3(1.0f);
  const float t =
      math::patternValue(uint32_t(procedural.pattern), objectPosition * procedural.scale, procedural.octaves);
  return glm::mix(procedural.colorA, procedural.colorB, t);
}

Volume bakeVolume(const ProceduralTexture& procedural, uint32_t size) {
  Volume volume{size, size, size, {}};
  volume.voxels.reserve(size_t(size) * size * size);
  for (uint32_t z = 0; z < size; ++z) {
    for (uint32_t y = 0; y < size; ++y) {
      for (uint32_t x = 0; x < size; ++x) {
        const glm::vec3 p = (glm::vec3(float(x), float(y), float(z)) + 0.5f) / float(size);
        volume.voxels.push_back(glm::vec4(proceduralColor(procedural, p), 1.0f));
      }
    }
  }
  return volume;
}

glm::vec4 sampleVolume(const Volume& volume, const glm::vec3& coordinate) {
  const glm::vec3 extent(float(volume.width), float(volume.height), float(volume.depth));
  const glm::vec3 texel = coordinate * extent - 0.5f;
  const glm::vec3 cell = glm::floor(texel), f = texel - cell;
  auto wrap = [](int32_t i, uint32_t n) { return uint32_t(((i % int32_t(n)) + int32_t(n)) % int32_t(n)); };
  auto voxel = [&](int32_t x, int32_t y, int32_t z) {
    const uint32_t i = wrap(x, volume.width), j = wrap(y, volume.height), k = wrap(z, volume.depth);
    return volume.voxels[(size_t(k) * volume.height + j) * volume.width + i];
  };
  const auto x = int32_t(cell.x), y = int32_t(cell.y), z = int32_t(cell.z);
  auto row = [&](int32_t dy, int32_t dz) {
    return glm::mix(voxel(x, y + dy, z + dz), voxel(x + 1, y + dy, z + dz), f.x);
  };
  return glm::mix(glm::mix(row(0, 0), row(1, 0), f.y), glm::mix(row(0, 1), row(1, 1), f.y), f.z);
}

}  // namespace prism::scene
