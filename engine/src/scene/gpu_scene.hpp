// A Scene on the device: vertex/index pools, a material buffer, textures and samplers,
// the draw list (one entry per primitive instance, also as a buffer of world and normal
// matrices) and the punctual lights. Uploaded once, headless.
#pragma once

#include <glm/mat4x4.hpp>

#include <vector>

#include "prism/context.hpp"
#include "scene/scene.hpp"
#include "vk/resources.hpp"

namespace prism::scene {

// The std430 layout of shaders/common/material.glsl's Material.
struct GpuMaterial {
  glm::vec4 baseColor;
  glm::vec4 emissive;  // w: occlusion strength
  glm::vec4 params;    // metallic, roughness, checker, shading model
  glm::vec4 baseTransform;
  glm::vec4 emissiveTransform;
  glm::vec4 metalRoughTransform;
  glm::vec4 occlusionTransform;
  glm::vec4 rotations;
  glm::vec4 transmission;  // transmission, ior, thickness, dispersion
  glm::vec4 attenuation;   // colour, distance
  glm::vec4 classic0;      // ambient, diffuse, specular, shininess
  glm::vec4 classic1;      // reflection, transmission, white mix, texture bits (material.glsl kHas*)
  glm::vec4 normalTransform;
  glm::vec4 heightTransform;
  glm::vec4 detail;        // normal scale, bump scale, normal rotation, height rotation
  glm::vec4 displacement;  // scale, bias, target edge pixels, mode (Displacement)
  glm::vec4 alpha;         // cutoff, specular factor, specular map rotation, alpha mode (AlphaMode)
  glm::vec4 specularTransform;
  glm::vec4 proceduralA;   // colour A, scale
  glm::vec4 proceduralB;   // colour B, octaves
  glm::vec4 volumeScale;   // w: procedural pattern
  glm::vec4 volumeOffset;  // w: parallax self-shadowing
  glm::vec4 lightMapTransform;
  glm::vec4 lightMap;       // factor, rotation
  glm::vec4 specularColor;  // rgb, w specular colour map rotation
  glm::vec4 specularColorTransform;
};
static_assert(sizeof(GpuMaterial) == 416);

struct Draw {
  glm::mat4 world;
  glm::vec3 centre;  // world-space centre of its bounds (sorting blended draws)
  uint32_t firstIndex;
  uint32_t indexCount;
  uint32_t material;
};

// The std430 layout of shaders/forward.vert's DrawTransform: one per Draw.
struct GpuDrawTransform {
  glm::mat4 world;
  glm::mat4 normal;  // inverse transpose of world's 3x3, in a mat4 for alignment; [3][3]: sign of det
};

// The std430 layout of shaders/common/lights.glsl's Light.
struct GpuLight {
  glm::vec4 positionType;    // xyz position, w type (0 directional, 1 point, 2 spot)
  glm::vec4 directionRange;  // xyz where it shines, w range (0: unlimited)
  glm::vec4 color;           // rgb colour x intensity
  glm::vec4 cone;            // spot: angle scale and offset (KHR_lights_punctual), 0, 0
};

// What a material's textures bind to (a white texel where it has none).
struct MaterialTextures {
  VkImageView baseColor;
  VkSampler baseColorSampler;
  VkImageView emissive;
  VkSampler emissiveSampler;
  VkImageView metallicRoughness;
  VkSampler metallicRoughnessSampler;
  VkImageView occlusion;
  VkSampler occlusionSampler;
  VkImageView normal;
  VkSampler normalSampler;
  VkImageView height;
  VkSampler heightSampler;
  VkImageView specular;
  VkSampler specularSampler;
  VkImageView lightMap;
  VkSampler lightMapSampler;
  VkImageView volume;  // 3D
  VkSampler volumeSampler;
  VkImageView specularColor;
  VkSampler specularColorSampler;
};

// What draw recording needs to know of a material on the CPU (pipeline and cull mode).
struct MaterialInfo {
  ShadingModel model = ShadingModel::MetalRough;
  bool transmissive = false;
  bool doubleSided = false;
  Displacement displacement = Displacement::None;
  bool surfaceDetail = false;  // a normal or height texture tilts the shading normal
  Parallax parallax = Parallax::None;
  AlphaMode alphaMode = AlphaMode::Opaque;
  uint32_t surfaceTextures =
      0;  // bits: 1 procedural pattern, 2 volume texture, 4 light map, 8 specular colour map
};

class GpuScene {
 public:
  static Result<GpuScene> upload(Context::State& state, const Scene& scene);

  VkBuffer vertexBuffer() const { return vertices_.get(); }
  VkBuffer indexBuffer() const { return indices_.get(); }
  // One GpuMaterial every materialStride() bytes (the device's uniform offset alignment):
  // shaders bind one material's range as a uniform block per draw.
  VkBuffer materialBuffer() const { return materials_.get(); }
  VkDeviceSize materialStride() const { return materialStride_; }
  VkBuffer drawTransformBuffer() const { return drawTransforms_.get(); }
  // Always at least one element; lightCount() says how many are real.
  VkBuffer lightBuffer() const { return lights_.get(); }
  uint32_t lightCount() const { return lightCount_; }
  const std::vector<Draw>& draws() const { return draws_; }
  const MaterialTextures& textures(uint32_t material) const { return materialTextures_[material]; }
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
