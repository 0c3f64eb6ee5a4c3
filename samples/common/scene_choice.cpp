#include "scene_choice.hpp"

#include <algorithm>
#include <cmath>

#include "prism/scene/bounds.hpp"
#include "prism/scene/default_scene.hpp"
#include "prism/scene/gltf_loader.hpp"
#include "prism/scene/showcase_scene.hpp"
#include "prism/scene/techniques_scene.hpp"

namespace prism::cli {

bool isGltfScene(const std::string& scene) {
  return scene != "default" && scene != "classic" && scene != "detail" && scene != "techniques";
}

Result<scene::Scene> loadScene(const std::string& scene, const std::optional<std::filesystem::path>& assetRoot) {
  if (isGltfScene(scene)) return scene::loadGltf(scene, {.allowedRoot = assetRoot});
  if (scene == "default") return scene::showcaseScene();
  if (scene == "classic") return scene::classicScene();
  if (scene == "detail") return scene::surfaceDetailScene();
  return scene::techniquesScene();
}

math::ViewCamera SceneFraming::camera(float aspect) const {
  return math::lookAtCamera(centre + direction * distance, centre, yfov, aspect, distance * 0.01f,
                            distance * 10.0f);
}

SceneFraming frameScene(const scene::Scene& scene) {
  const scene::Bounds bounds = scene::worldBounds(scene);
  SceneFraming framing;
  framing.centre = bounds.centre();
  const float radius = std::max(1e-3f, 0.5f * glm::length(bounds.hi - bounds.lo));
  framing.distance = radius / std::sin(0.5f * framing.yfov) * 1.1f;
  framing.direction = glm::vec3(0.0f, 0.3f, 1.0f) / std::sqrt(1.09f);
  return framing;
}

math::ViewCamera openingCamera(const scene::Scene& scene, float aspect) {
  if (!scene.cameras.empty()) return scene.cameras.front().viewCamera(aspect);
  return frameScene(scene).camera(aspect);
}

}  // namespace prism::cli
