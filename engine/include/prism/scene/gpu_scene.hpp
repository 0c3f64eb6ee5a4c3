// A Scene on the device: vertex/index pools, a material buffer (one material every
// uniform offset alignment), textures and samplers, the draw list (one entry per
// primitive instance, also as a buffer of world and normal matrices) and the punctual
// lights, seen by the passes as a SceneView. Uploaded once; copies share the device
// objects.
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
  // Headless contexts: uploads and waits for it.
  static Result<GpuScene> upload(Context& context, const Scene& scene);
  // Any context (a host's): records every upload into `commands` (outside a render pass),
  // which the host submits before the first frame that draws the scene, or records that
  // frame after it. Prism submits nothing. The staging memory stays until releaseStaging(),
  // which the host calls once that submission has completed; until then view() says the
  // buffers were last written by transfers (bufferState), so frames wait for them.
  static Result<GpuScene> record(Context& context, const Scene& scene, VkCommandBuffer commands);
  void releaseStaging();

  // What the forward and capture passes draw; valid as long as this scene.
  SceneView view() const;
  const std::vector<Draw>& draws() const;
  const MaterialInfo& info(uint32_t material) const;

 private:
  static Result<GpuScene> create(Context& context, const Scene& scene, VkCommandBuffer commands);
  struct Impl;  // buffers, images, views, samplers
  std::shared_ptr<Impl> impl_;
};

}  // namespace prism::scene
