// A Scene on the device: vertex/index pools, a material buffer (one material every
// uniform offset alignment), textures and samplers, the draw list (one entry per
// primitive instance, also as a buffer of world and normal matrices) and the punctual
// lights, seen by the passes as a SceneView. Uploaded once, headless.
#pragma once

#include <glm/mat4x4.hpp>

#include <vector>

#include "passes/scene_view.hpp"
#include "prism/context.hpp"
#include "scene/scene.hpp"
#include "vk/resources.hpp"

namespace prism::scene {

class GpuScene {
 public:
  static Result<GpuScene> upload(vk::ContextState& state, const Scene& scene);

  // What the forward and capture passes draw; valid as long as this scene.
  SceneView view() const;
  const std::vector<Draw>& draws() const { return draws_; }
  const MaterialInfo& info(uint32_t material) const { return materialInfo_[material]; }

 private:
  vk::Buffer vertices_, indices_, materials_, drawTransforms_, lights_;
  uint32_t lightCount_ = 0;
  VkDeviceSize materialStride_ = sizeof(GpuMaterial);
  std::vector<vk::Image> images_;
  std::vector<vk::ImageView> views_;
  std::vector<vk::Sampler> samplers_;  // one per scene texture, then the default
  std::vector<vk::Image> volumes_;     // the scene's, then a white voxel
  std::vector<vk::ImageView> volumeViews_;
  vk::Sampler volumeSampler_;
  std::vector<Draw> draws_;
  std::vector<MaterialTextures> materialTextures_;
  std::vector<MaterialInfo> materialInfo_;
};

}  // namespace prism::scene
