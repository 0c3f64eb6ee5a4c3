#include "math/ggx.hpp"

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>

namespace prism::math {

float roughnessForMip(uint32_t mip, uint32_t mipCount) {
  return mipCount <= 1 ? 0.0f : float(mip) / float(mipCount - 1);
}

float mipForRoughness(float roughness, uint32_t mipCount) {
  return mipCount <= 1 ? 0.0f : std::clamp(roughness, 0.0f, 1.0f) * float(mipCount - 1);
}

glm::vec2 hammersley(uint32_t i, uint32_t n) {
  uint32_t bits = i;  // radical inverse in base 2: reverse the bits
  bits = (bits << 16u) | (bits >> 16u);
  bits = ((bits & 0x55555555u) << 1u) | ((bits & 0xAAAAAAAAu) >> 1u);
  bits = ((bits & 0x33333333u) << 2u) | ((bits & 0xCCCCCCCCu) >> 2u);
  bits = ((bits & 0x0F0F0F0Fu) << 4u) | ((bits & 0xF0F0F0F0u) >> 4u);
  bits = ((bits & 0x00FF00FFu) << 8u) | ((bits & 0xFF00FF00u) >> 8u);
  return {float(i) / float(n), float(bits) * 2.3283064365386963e-10f};
}

float ggxDistribution(float noh, float alpha) {
  const float a2 = alpha * alpha;
  const float d = noh * noh * (a2 - 1.0f) + 1.0f;
  return a2 / (glm::pi<float>() * d * d);
}

glm::vec3 importanceSampleGgx(const glm::vec2& xi, float alpha, const glm::vec3& normal) {
  const float phi = glm::two_pi<float>() * xi.x;
  const float cosTheta = std::sqrt((1.0f - xi.y) / (1.0f + (alpha * alpha - 1.0f) * xi.y));
  const float sinTheta = std::sqrt(std::max(0.0f, 1.0f - cosTheta * cosTheta));
  const glm::vec3 h(sinTheta * std::cos(phi), sinTheta * std::sin(phi), cosTheta);
  // Tangent frame around the normal.
  const glm::vec3 up = std::abs(normal.z) < 0.999f ? glm::vec3(0, 0, 1) : glm::vec3(1, 0, 0);
  const glm::vec3 tangent = glm::normalize(glm::cross(up, normal));
  const glm::vec3 bitangent = glm::cross(normal, tangent);
  return glm::normalize(tangent * h.x + bitangent * h.y + normal * h.z);
}

float smithGgxCorrelatedVisibility(float nov, float nol, float alpha) {
  const float a2 = alpha * alpha;
  const float v = nol * std::sqrt(nov * nov * (1.0f - a2) + a2);
  const float l = nov * std::sqrt(nol * nol * (1.0f - a2) + a2);
  return 0.5f / (v + l);
}

glm::vec2 integrateSpecularBrdf(float nov, float roughness, uint32_t samples) {
  const float alpha = roughness * roughness;
  const glm::vec3 n(0, 0, 1);
  const glm::vec3 v(std::sqrt(std::max(0.0f, 1.0f - nov * nov)), 0.0f, nov);
  double a = 0.0, b = 0.0;
  for (uint32_t i = 0; i < samples; ++i) {
    const glm::vec3 h = importanceSampleGgx(hammersley(i, samples), alpha, n);
    const glm::vec3 l = 2.0f * glm::dot(v, h) * h - v;
    const float nol = l.z;
    if (nol <= 0.0f) continue;
    const float noh = std::max(h.z, 0.0f), voh = std::max(glm::dot(v, h), 0.0f);
    // f_r cos / pdf with pdf(l) = D (n.h) / (4 v.h): D cancels.
    const float weight = smithGgxCorrelatedVisibility(nov, nol, alpha) * 4.0f * voh * nol / noh;
    const float fresnel = std::pow(1.0f - voh, 5.0f);
    a += (1.0 - fresnel) * weight;
    b += fresnel * weight;
  }
  return {float(a / samples), float(b / samples)};
}

float averageSpecularAlbedo(float roughness, uint32_t steps, uint32_t samples) {
  double sum = 0.0;
  for (uint32_t i = 0; i < steps; ++i) {
    const float mu = (float(i) + 0.5f) / float(steps);
    const glm::vec2 ab = integrateSpecularBrdf(mu, roughness, samples);
    sum += double(ab.x + ab.y) * mu;
  }
  return float(2.0 * sum / steps);
}

}  // namespace prism::math
