#include "prism/scene/bounds.hpp"

#include <glm/common.hpp>
#include <glm/mat4x4.hpp>

#include <limits>

namespace prism::scene {

Bounds worldBounds(const Scene& scene) {
  Bounds bounds{glm::vec3(std::numeric_limits<float>::max()), glm::vec3(-std::numeric_limits<float>::max())};
  for (const Instance& instance : scene.instances) {
    for (const Primitive& primitive : scene.meshes[instance.mesh].primitives) {
      for (uint32_t i = 0; i < primitive.indexCount; ++i) {
        const glm::vec3& local = scene.vertices[scene.indices[primitive.firstIndex + i]].position;
        const glm::vec3 p = glm::vec3(instance.world * glm::vec4(local, 1.0f));
        bounds.lo = glm::min(bounds.lo, p);
        bounds.hi = glm::max(bounds.hi, p);
      }
    }
  }
  return bounds;
}

}  // namespace prism::scene
