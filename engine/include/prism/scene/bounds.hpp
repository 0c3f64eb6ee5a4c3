// The world-space box around every instanced vertex of a scene.
#pragma once

#include <glm/vec3.hpp>

#include "prism/scene/scene.hpp"

namespace prism::scene {

struct Bounds {
  glm::vec3 lo, hi;  // lo > hi on every axis for a scene with no geometry
  glm::vec3 centre() const { return 0.5f * (lo + hi); }
};

Bounds worldBounds(const Scene& scene);

}  // namespace prism::scene
