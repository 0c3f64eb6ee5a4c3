#include "math/optics.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace prism::math {

glm::vec3 reflectDirection(const glm::vec3& incident, const glm::vec3& n) {
  return incident - 2.0f * glm::dot(n, incident) * n;
}

std::optional<glm::vec3> refractDirection(const glm::vec3& incident, const glm::vec3& n, float eta) {
  const float cosI = -glm::dot(n, incident);
  const float sin2T = eta * eta * (1.0f - cosI * cosI);
  if (sin2T > 1.0f) return std::nullopt;
  const float cosT = std::sqrt(1.0f - sin2T);
  return eta * incident + (eta * cosI - cosT) * n;
}

float fresnelDielectric(float cosIncident, float eta) {
  const float cosI = std::clamp(cosIncident, 0.0f, 1.0f);
  const float sin2T = eta * eta * (1.0f - cosI * cosI);
  if (sin2T >= 1.0f) return 1.0f;
  const float cosT = std::sqrt(1.0f - sin2T);
  // s and p amplitudes with n1 = eta, n2 = 1 (only the ratio matters).
  const float rs = (eta * cosI - cosT) / (eta * cosI + cosT);
  const float rp = (cosI - eta * cosT) / (cosI + eta * cosT);
  return 0.5f * (rs * rs + rp * rp);
}

glm::vec3 dispersionIors(float ior, float dispersion) {
  const float half = (ior - 1.0f) * dispersion / 40.0f;
  return {ior - half, ior, ior + half};
}

}  // namespace prism::math
