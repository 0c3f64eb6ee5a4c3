// The scenes the sample tools take by name (--scene default|classic|detail|techniques or
// a glTF file) and the camera they open with, shared so prism-render and prism-viewer
// show a scene from the same place.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "prism/math/view_camera.hpp"
#include "prism/result.hpp"
#include "prism/scene/scene.hpp"

namespace prism::cli {

bool isGltfScene(const std::string& scene);
// A built-in scene by name, or the glTF file `scene` (uris confined to its folder or
// `assetRoot`).
Result<scene::Scene> loadScene(const std::string& scene, const std::optional<std::filesystem::path>& assetRoot);

// Where a camera framing the whole scene stands: looking at the bounds' centre from the
// front and a little above, far enough for the bounding sphere to fit a 45 degree view.
struct SceneFraming {
  glm::vec3 centre{0.0f};
  glm::vec3 direction{0.0f, 0.0f, 1.0f};  // from the centre towards the eye
  float distance = 1.0f;
  float yfov = 0.7853982f;
  math::ViewCamera camera(float aspect) const;
};
SceneFraming frameScene(const scene::Scene& scene);

// The scene's first camera, or else the framing one.
math::ViewCamera openingCamera(const scene::Scene& scene, float aspect);

}  // namespace prism::cli
