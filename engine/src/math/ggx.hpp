// GGX (Trowbridge-Reitz) pieces shared by the specular prefilter, the BRDF LUT and
// their CPU references. alpha = roughness^2.
//
// Specular mip chain: level m of M holds roughness(m) = m / (M - 1) (level 0 is the
// unfiltered environment); the forward shader reads mip(roughness) = roughness (M - 1).
#pragma once

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cstdint>

namespace prism::math {

float roughnessForMip(uint32_t mip, uint32_t mipCount);
float mipForRoughness(float roughness, uint32_t mipCount);

// The i-th of n points of the Hammersley set in [0, 1)^2.
glm::vec2 hammersley(uint32_t i, uint32_t n);

// GGX normal distribution D(h) for cos(n, h).
float ggxDistribution(float noh, float alpha);

// A half vector around `normal`, distributed with pdf D(h) (n.h) over half-vector
// solid angle, for the sample point xi.
glm::vec3 importanceSampleGgx(const glm::vec2& xi, float alpha, const glm::vec3& normal);

// Height-correlated Smith visibility V = G / (4 (n.l)(n.v)).
float smithGgxCorrelatedVisibility(float nov, float nol, float alpha);

// Split-sum scale and bias (A, B) of the specular BRDF with F0 = 1 weight A and a
// constant-one F90 term B: integral of f_r cos = F0 A + B, by `samples` importance samples.
glm::vec2 integrateSpecularBrdf(float nov, float roughness, uint32_t samples);

// Average directional albedo for F0 = 1, E_avg = 2 integral of (A + B)(mu) mu dmu, by the
// midpoint rule over `steps` values of mu (the LUT's texel centres) at `samples` each.
float averageSpecularAlbedo(float roughness, uint32_t steps, uint32_t samples);

}  // namespace prism::math
