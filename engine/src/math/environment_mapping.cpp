#include "math/environment_mapping.hpp"

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>

#include <algorithm>
#include <cmath>

namespace prism::math {

glm::vec2 equirectFromDirection(const glm::vec3& direction) {
  const glm::vec3 d = glm::normalize(direction);
  const float u = std::atan2(d.x, -d.z) / glm::two_pi<float>() + 0.5f;
  const float v = std::acos(std::clamp(d.y, -1.0f, 1.0f)) / glm::pi<float>();
  return {u, v};
}

glm::vec3 directionFromEquirect(const glm::vec2& uv) {
  const float phi = (uv.x - 0.5f) * glm::two_pi<float>();  // longitude from -Z towards +X
  const float theta = uv.y * glm::pi<float>();             // polar angle from +Y
  const float sinTheta = std::sin(theta);
  return {sinTheta * std::sin(phi), std::cos(theta), -sinTheta * std::cos(phi)};
}

glm::vec2 sphereMapFromDirection(const glm::vec3& direction) {
  // The ball's normal halves the angle between the view ray back to the camera (+Z)
  // and the reflected direction.
  const glm::vec3 r = glm::normalize(direction);
  const float m = 2.0f * std::sqrt(r.x * r.x + r.y * r.y + (r.z + 1.0f) * (r.z + 1.0f));
  if (m < 1e-12f) return {0.5f, 0.0f};  // exactly -Z: anywhere on the rim; pick the top
  return {0.5f + r.x / m, 0.5f - r.y / m};
}

glm::vec3 directionFromSphereMap(const glm::vec2& uv) {
  float x = 2.0f * uv.x - 1.0f;
  float y = 1.0f - 2.0f * uv.y;
  const float r2 = x * x + y * y;
  if (r2 > 1.0f) {
    const float scale = 1.0f / std::sqrt(r2);
    x *= scale;
    y *= scale;
  }
  const float nz = std::sqrt(std::max(0.0f, 1.0f - x * x - y * y));
  // Reflect the view ray (0, 0, -1) about the normal (x, y, nz).
  return glm::normalize(glm::vec3(2.0f * nz * x, 2.0f * nz * y, 2.0f * nz * nz - 1.0f));
}

}  // namespace prism::math
