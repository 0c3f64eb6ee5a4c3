#include "prism/math/sh9.hpp"

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include "math/cube_map.hpp"

namespace prism::math {

std::array<double, 9> shBasis(const glm::dvec3& d) {
  return {0.282095,
          0.488603 * d.y,
          0.488603 * d.z,
          0.488603 * d.x,
          1.092548 * d.x * d.y,
          1.092548 * d.y * d.z,
          0.315392 * (3.0 * d.z * d.z - 1.0),
          1.092548 * d.x * d.z,
          0.546274 * (d.x * d.x - d.y * d.y)};
}

Sh9 projectCube(const CubeRgba32f& cube) {
  Sh9 sh;
  for (uint32_t face = 0; face < 6; ++face) {
    for (uint32_t y = 0; y < cube.size; ++y) {
      for (uint32_t x = 0; x < cube.size; ++x) {
        const glm::dvec3 d = cubeTexelDirection(CubeFace(face), x, y, cube.size);
        const double weight = cubeTexelSolidAngle(x, y, cube.size);
        const float* texel = cube.faces[face].at(x, y);
        const glm::dvec3 radiance(texel[0], texel[1], texel[2]);
        const auto basis = shBasis(d);
        for (int i = 0; i < 9; ++i) sh.coefficients[i] += radiance * (basis[i] * weight);
      }
    }
  }
  return sh;
}

glm::dvec3 shIrradiance(const Sh9& sh, const glm::dvec3& normal) {
  constexpr double kPi = glm::pi<double>();
  const double bandWeight[9] = {kPi,     2.0 * kPi / 3, 2.0 * kPi / 3, 2.0 * kPi / 3, kPi / 4,
                                kPi / 4, kPi / 4,       kPi / 4,       kPi / 4};
  const auto basis = shBasis(glm::normalize(normal));
  glm::dvec3 irradiance(0.0);
  for (int i = 0; i < 9; ++i) irradiance += sh.coefficients[i] * (bandWeight[i] * basis[i]);
  return irradiance;
}

}  // namespace prism::math

namespace prism::math {

glm::dvec3 cosineIrradiance(const CubeRgba32f& cube, const glm::dvec3& normal) {
  const glm::dvec3 n = glm::normalize(normal);
  glm::dvec3 sum(0.0);
  for (uint32_t face = 0; face < 6; ++face) {
    for (uint32_t y = 0; y < cube.size; ++y) {
      for (uint32_t x = 0; x < cube.size; ++x) {
        const double cosine = glm::dot(n, glm::dvec3(cubeTexelDirection(CubeFace(face), x, y, cube.size)));
        if (cosine <= 0.0) continue;
        const float* texel = cube.faces[face].at(x, y);
        sum += glm::dvec3(texel[0], texel[1], texel[2]) * (cosine * cubeTexelSolidAngle(x, y, cube.size));
      }
    }
  }
  return sum;
}

}  // namespace prism::math
