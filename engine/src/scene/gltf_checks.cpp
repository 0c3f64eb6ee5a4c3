#include "scene/gltf_checks.hpp"

#include <glm/geometric.hpp>
#include <glm/mat3x3.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <cmath>

#include "prism/scene/bounds.hpp"

namespace prism::scene {
namespace {

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

bool inUnitRange(float v) { return v >= 0.0f && v <= 1.0f; }

}  // namespace

std::string orientingTransformProblem(const glm::mat4& world) {
  for (int column = 0; column < 4; ++column)
    if (!finite(glm::vec3(world[column])) || !std::isfinite(world[column][3]))
      return "its world transform is not finite";
  // Relative to its scale, so a tiny but uniform scale still orients.
  const glm::mat3 m(world);
  const float scale = std::max({glm::length(m[0]), glm::length(m[1]), glm::length(m[2])});
  if (!(scale > 0.0f) || !(std::abs(glm::determinant(m / scale)) > 1e-6f))
    return "its world transform is singular (a scale of 0?): it has no direction";
  return {};
}

std::string materialFactorsProblem(const Material& material, float emissiveStrength) {
  for (int c = 0; c < 4; ++c)
    if (!inUnitRange(material.baseColor[c])) return "baseColorFactor must be in [0, 1]";
  if (!inUnitRange(material.metallic)) return "metallicFactor must be in [0, 1]";
  if (!inUnitRange(material.roughness)) return "roughnessFactor must be in [0, 1]";
  for (int c = 0; c < 3; ++c)
    if (!inUnitRange(material.emissive[c] / std::max(emissiveStrength, 1e-30f)))
      return "emissiveFactor must be in [0, 1]";
  if (!(emissiveStrength >= 0.0f) || !(emissiveStrength <= kMaxEmission))
    return "emissiveStrength must be from 0 to " + std::to_string(kMaxEmission);
  return {};
}

std::string sceneExtentProblem(const Scene& scene) {
  const Bounds bounds = worldBounds(scene);
  const float extent = std::max({std::abs(bounds.lo.x), std::abs(bounds.lo.y), std::abs(bounds.lo.z),
                                 std::abs(bounds.hi.x), std::abs(bounds.hi.y), std::abs(bounds.hi.z)});
  if (!finite(bounds.lo) || !finite(bounds.hi) || !(extent <= kMaxWorldCoordinate)) {
    return "its geometry reaches " + std::to_string(extent) + " in world space, past the " +
           std::to_string(kMaxWorldCoordinate) + " Prism draws (a huge scale or vertex?)";
  }
  for (const Camera& camera : scene.cameras) {
    const glm::vec3 eye(camera.world[3]);
    const glm::vec3 corner = glm::max(glm::abs(bounds.lo - eye), glm::abs(bounds.hi - eye));
    if (camera.znear > glm::length(corner)) {
      return "camera '" + camera.name + "': znear " + std::to_string(camera.znear) +
             " lies beyond everything in the scene (at most " + std::to_string(glm::length(corner)) +
             " away)";
    }
  }
  return {};
}

}  // namespace prism::scene
