// A Scene on the device: vertex/index pools, a material buffer (one material every
// uniform offset alignment), textures and samplers, the draw list (one entry per
// primitive instance, also as a buffer of world and normal matrices) and the punctual
// lights, seen by the passes as a SceneView. Uploaded once, headless; copies share the
// device objects.
#pragma once

#include <glm/mat4x4.hpp>

#include <memory>
#include <vector>

#include "prism/context.hpp"
#include "prism/passes/scene_view.hpp"
#include "prism/scene/scene.hpp"

namespace prism::scene {

class GpuScene {
 public:
  static Result<GpuScene> upload(Context& context, const Scene& scene);

  // What the forward and capture passes draw; valid as long as this scene.
  SceneView view() const;
  const std::vector<Draw>& draws() const;
  const MaterialInfo& info(uint32_t material) const;

 private:
  struct Impl;  // buffers, images, views, samplers
  std::shared_ptr<const Impl> impl_;
};

}  // namespace prism::scene
