// A scene as Prism renders it: one vertex/index pool, meshes of primitives, instances
// with world matrices, glTF-style metal/rough materials, textures, cameras and a probe.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cstdint>
#include <string>
#include <vector>

#include "prism/image.hpp"

namespace prism::scene {

struct Vertex {
  glm::vec3 position;
  glm::vec3 normal;
  glm::vec2 uv;
};

// A texture use: which image and sampler, and its KHR_texture_transform.
struct TextureRef {
  int32_t texture = -1;  // index into Scene::textures, -1 for none
  glm::vec2 offset{0.0f};
  glm::vec2 scale{1.0f};
  float rotation = 0.0f;
};

struct Material {
  std::string name;
  glm::vec4 baseColor{1.0f};
  float metallic = 1.0f;
  float roughness = 1.0f;
  glm::vec3 emissive{0.0f};  // already times KHR_materials_emissive_strength
  float normalScale = 1.0f;
  float occlusionStrength = 1.0f;
  bool checker = false;  // procedural checker (world xz), for the default scene's floor
  TextureRef baseColorTexture, metallicRoughnessTexture, normalTexture, occlusionTexture, emissiveTexture;
};

enum class Filter : uint8_t { Nearest, Linear };
enum class Wrap : uint8_t { Repeat, ClampToEdge, MirroredRepeat };

struct Texture {
  uint32_t image = 0;  // index into Scene::images
  Filter magFilter = Filter::Linear, minFilter = Filter::Linear, mipFilter = Filter::Linear;
  Wrap wrapU = Wrap::Repeat, wrapV = Wrap::Repeat;
  bool srgb = false;  // the image holds sRGB-encoded colour (base colour, emissive)
};

struct Primitive {
  uint32_t firstIndex = 0;
  uint32_t indexCount = 0;
  uint32_t material = 0;
};

struct Mesh {
  std::string name;
  std::vector<Primitive> primitives;
};

struct Instance {
  uint32_t mesh = 0;
  glm::mat4 world{1.0f};
};

struct Camera {
  std::string name;
  glm::mat4 world{1.0f};
  float yfov = 0.8f;
  float aspect = 0.0f;  // 0: the viewport's
  float znear = 0.05f;
  float zfar = 100.0f;
};

struct Scene {
  std::vector<Vertex> vertices;
  std::vector<uint32_t> indices;  // absolute into vertices
  std::vector<Mesh> meshes;
  std::vector<Instance> instances;
  std::vector<Material> materials;
  std::vector<ImageRgba32f> images;  // as stored: sRGB-encoded colour is decoded at upload
  std::vector<Texture> textures;
  std::vector<Camera> cameras;
  glm::vec3 probe{0.0f};
};

}  // namespace prism::scene
