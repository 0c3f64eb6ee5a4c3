// Real spherical harmonics up to band 2 (9 coefficients) and the Ramamoorthi-Hanrahan
// irradiance from them: the CPU reference of the SH9 pass.
//
// Basis order (the order of Sh9::coefficients and of sh9.json): Y00, Y1-1, Y10, Y11,
// Y2-2, Y2-1, Y20, Y21, Y22 with, for a unit direction (x, y, z):
//   0.282095, 0.488603 y, 0.488603 z, 0.488603 x, 1.092548 xy, 1.092548 yz,
//   0.315392 (3z^2 - 1), 1.092548 xz, 0.546274 (x^2 - y^2).
#pragma once

#include <glm/vec3.hpp>

#include <array>

#include "prism/image.hpp"

namespace prism::math {

struct Sh9 {
  std::array<glm::dvec3, 9> coefficients{};
};

std::array<double, 9> shBasis(const glm::dvec3& direction);

// L_lm = sum over all texels of L(texel) Y_lm(texel direction) solid angle(texel).
Sh9 projectCube(const CubeRgba32f& cube);

// E(n) = sum A_l L_lm Y_lm(n) with A_0 = pi, A_1 = 2pi/3, A_2 = pi/4.
glm::dvec3 shIrradiance(const Sh9& sh, const glm::dvec3& normal);

}  // namespace prism::math

namespace prism::math {

// The reference irradiance: E(n) = sum over all texels of L max(0, n.d) solid angle.
glm::dvec3 cosineIrradiance(const CubeRgba32f& cube, const glm::dvec3& normal);

}  // namespace prism::math
