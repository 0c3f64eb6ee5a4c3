// A scene as Prism renders it: one vertex/index pool, meshes of primitives, instances
// with world matrices, glTF-style metal/rough materials, textures, cameras, punctual
// lights and a probe.
#pragma once

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include <cstdint>
#include <string>
#include <vector>

#include "prism/image.hpp"
#include "prism/math/view_camera.hpp"
#include "prism/passes/material.hpp"
#include "prism/passes/scene_view.hpp"

namespace prism::scene {

// The vertex layout, the material model and lights are the forward pass's
// (prism/passes/scene_view.hpp, prism/passes/material.hpp); a scene is made of them.
using prism::AlphaMode;
using prism::ClassicTerms;
using prism::Displacement;
using prism::Light;
using prism::LightType;
using prism::Material;
using prism::Parallax;
using prism::Pattern;
using prism::ProceduralTexture;
using prism::ShadingModel;
using prism::TextureRef;
using prism::Vertex;
using prism::VolumeRef;

// A 3D texture (RGBA, linear): texel (x, y, z) at voxels[((z * height) + y) * width + x].
struct Volume {
  uint32_t width = 0, height = 0, depth = 0;
  std::vector<glm::vec4> voxels;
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
  float zfar = 100.0f;  // infinity: an infinite projection (glTF's, when zfar is absent)
  // As the forward pass's camera: its own aspect ratio when it has one, else the viewport's.
  math::ViewCamera viewCamera(float viewportAspect) const {
    return math::cameraFromWorld(world, yfov, aspect > 0.0f ? aspect : viewportAspect, znear, zfar);
  }
};

struct Scene {
  std::vector<Vertex> vertices;
  std::vector<uint32_t> indices;  // absolute into vertices
  std::vector<Mesh> meshes;
  std::vector<Instance> instances;
  std::vector<Material> materials;
  std::vector<ImageRgba32f> images;  // as stored: sRGB-encoded colour is decoded at upload
  std::vector<Texture> textures;
  std::vector<Volume> volumes;
  std::vector<Camera> cameras;
  std::vector<Light> lights;
  glm::vec3 probe{0.0f};
};

}  // namespace prism::scene
