// Procedural geometry appended to a scene's vertex/index pool.
#pragma once

#include "prism/scene/scene.hpp"

namespace prism::scene {

class MeshBuilder {
 public:
  explicit MeshBuilder(Scene& scene) : scene_(scene) {}

  // A quad from `corner` spanning `u` and `v`, facing u x v (counter-clockwise seen from there).
  void quad(const glm::vec3& corner, const glm::vec3& u, const glm::vec3& v, uint32_t material);
  // An axis-aligned box centred at `centre` with half extents `half`, facing outward.
  void box(const glm::vec3& centre, const glm::vec3& half, uint32_t material);
  // A UV sphere (no hash functions: exact, repeatable positions).
  void sphere(const glm::vec3& centre, float radius, uint32_t rings, uint32_t segments, uint32_t material);

  // Ends the current mesh: everything added since the last finish becomes one mesh
  // instance (one primitive per material, in order of first use).
  uint32_t finish(const std::string& name, const glm::mat4& world = glm::mat4(1.0f));

 private:
  void triangle(uint32_t a, uint32_t b, uint32_t c, uint32_t material);
  Scene& scene_;
  std::vector<std::pair<uint32_t, std::vector<uint32_t>>> pending_;  // material -> indices
};

}  // namespace prism::scene
