// Cubes for tests: every texel holds f(direction through its centre).
#pragma once

#include <glm/gtc/packing.hpp>
#include <glm/vec3.hpp>

#include "math/cube_map.hpp"
#include "prism/image.hpp"

namespace prism::test {

enum class Precision { Float, Half };  // Half: rounded as an RGBA16F texture stores it

template <typename Radiance>
CubeRgba32f cubeFromDirections(uint32_t size, Radiance radiance, Precision precision = Precision::Float) {
  CubeRgba32f cube;
  cube.size = size;
  for (uint32_t face = 0; face < 6; ++face) {
    cube.faces[face] = ImageRgba32f::filled(size, size, 0, 0, 0, 1);
    for (uint32_t y = 0; y < size; ++y) {
      for (uint32_t x = 0; x < size; ++x) {
        const glm::vec3 value = radiance(math::cubeTexelDirection(math::CubeFace(face), x, y, size));
        float* p = cube.faces[face].at(x, y);
        for (int c = 0; c < 3; ++c) {
          p[c] = precision == Precision::Half ? glm::unpackHalf1x16(glm::packHalf1x16(value[c])) : value[c];
        }
      }
    }
  }
  return cube;
}

// A cube of one radiance everywhere (a black or a white furnace environment).
inline CubeRgba32f uniformCube(uint32_t size, const glm::vec3& radiance) {
  return cubeFromDirections(size, [&](const glm::vec3&) { return radiance; });
}

}  // namespace prism::test
