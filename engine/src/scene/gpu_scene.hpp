// A Scene on the device: vertex/index pools, a material buffer, textures and samplers,
// and the draw list (one entry per primitive instance). Uploaded once, headless.
#pragma once

#include <glm/mat4x4.hpp>

#include <vector>

#include "prism/context.hpp"
#include "scene/scene.hpp"
#include "vk/resources.hpp"

namespace prism::scene {

// The std430 layout of shaders/capture.frag's Material.
struct GpuMaterial {
  glm::vec4 baseColor;
  glm::vec4 emissive;
  glm::vec4 params;  // metallic, roughness, checker, 0
  glm::vec4 baseTransform;
  glm::vec4 emissiveTransform;
  glm::vec4 rotations;
};
static_assert(sizeof(GpuMaterial) == 96);

struct Draw {
  glm::mat4 world;
  uint32_t firstIndex;
  uint32_t indexCount;
  uint32_t material;
};

// What a material's textures bind to (a white texel where it has none).
struct MaterialTextures {
  VkImageView baseColor;
  VkSampler baseColorSampler;
  VkImageView emissive;
  VkSampler emissiveSampler;
};

class GpuScene {
 public:
  static Result<GpuScene> upload(Context::State& state, const Scene& scene);

  VkBuffer vertexBuffer() const { return vertices_.get(); }
  VkBuffer indexBuffer() const { return indices_.get(); }
  VkBuffer materialBuffer() const { return materials_.get(); }
  const std::vector<Draw>& draws() const { return draws_; }
  const MaterialTextures& textures(uint32_t material) const { return materialTextures_[material]; }

 private:
  vk::Buffer vertices_, indices_, materials_;
  std::vector<vk::Image> images_;
  std::vector<vk::ImageView> views_;
  std::vector<vk::Sampler> samplers_;  // one per scene texture, then the default
  std::vector<Draw> draws_;
  std::vector<MaterialTextures> materialTextures_;
};

}  // namespace prism::scene
